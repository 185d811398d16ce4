# Fails when a source file includes a folder its layer may not depend on (cmake/SwarmboxLayers.cmake)
# or a third-party header outside the one folder allowed to use it.
#   cmake -DTABLE=build/layers.txt -DSOURCE_DIR=. -P cmake/check_layers.cmake
# Exit status 0 and no output when the tree keeps its layers.
if(NOT TABLE OR NOT SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DTABLE=layers.txt -DSOURCE_DIR=dir -P check_layers.cmake")
endif()

# Third-party headers and the only folder (prefix) that may include them.
set(third_party
  "box2d/=sim/physics/box2d/"
  "yaml-cpp/=sim/scenario/"
  "GL/=render/"
  "stb_=render/"
  "libavcodec/=render/"
  "libavformat/=render/"
  "libswscale/=render/"
  "libavutil/=render/"
  "gif_lib=render/"
  "CLI/=app/"
  "hdf5=sim/recording/"
  "H5Cpp=sim/recording/")

file(STRINGS ${TABLE} rows)
set(folders "")
foreach(row IN LISTS rows)
  string(REPLACE " " ";" fields "${row}")
  list(GET fields 1 folder)
  list(SUBLIST fields 2 -1 allowed)
  list(APPEND folders ${folder})
  set(allowed_${folder} ${allowed})
endforeach()
# Longer folders first, so sim/physics/box2d/x.cpp belongs to sim/physics, not to a shorter match.
list(SORT folders)
list(REVERSE folders)

set(violations "")
foreach(folder IN LISTS folders)
  file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/${folder}/*.cpp
       ${SOURCE_DIR}/${folder}/*.hpp)
  foreach(file IN LISTS files)
    # The file's own layer: the longest layer folder that holds it.
    set(owner "")
    foreach(candidate IN LISTS folders)
      string(FIND "${file}" "${candidate}/" at)
      if(at EQUAL 0)
        string(LENGTH "${candidate}" length)
        string(LENGTH "${owner}" owner_length)
        if(length GREATER owner_length)
          set(owner ${candidate})
        endif()
      endif()
    endforeach()
    if(NOT owner STREQUAL folder)
      continue()
    endif()
    file(STRINGS ${SOURCE_DIR}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*" "\\1" header "${line}")
      # A project header: its folder must be one of the owner's allowed folders.
      set(project_header FALSE)
      foreach(candidate IN LISTS folders)
        string(FIND "${header}" "${candidate}/" at)
        if(at EQUAL 0)
          set(project_header TRUE)
        endif()
      endforeach()
      if(project_header)
        set(ok FALSE)
        foreach(allowed IN LISTS allowed_${owner})
          string(FIND "${header}" "${allowed}/" at)
          if(at EQUAL 0)
            set(ok TRUE)  # (sim/physics also covers its box2d/ and kinematic/ folders)
          endif()
        endforeach()
        if(NOT ok)
          list(APPEND violations "${file}: includes ${header}, but ${owner} may only include ${allowed_${owner}}")
        endif()
        continue()
      endif()
      foreach(rule IN LISTS third_party)
        string(REPLACE "=" ";" parts "${rule}")
        list(GET parts 0 prefix)
        list(GET parts 1 home)
        string(FIND "${header}" "${prefix}" at)
        string(FIND "${file}" "${home}" inside)
        if(at EQUAL 0 AND NOT inside EQUAL 0)
          list(APPEND violations "${file}: includes <${header}>, which only ${home} may use")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layering violations (see cmake/SwarmboxLayers.cmake):\n  ${text}")
endif()
