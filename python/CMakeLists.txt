# The Python module (docs/python.md): swarmbox/__init__.py + the extension _swarmbox (pybind11,
# numpy arrays), built into build/python/swarmbox/ (PYTHONPATH=build/python) and installed to
# PREFIX/${SWARMBOX_PYTHON_DIR}: lib/python3.X/dist-packages, where Debian's /usr/bin/python3
# looks for the default prefix /usr/local. It links the layers' static PIC libraries (no
# libswarmbox.so to find at run time).
set(SWARMBOX_PYTHON_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the swarmbox Python package, relative to the prefix")
pybind11_add_module(swarmbox_python MODULE module.cpp)
set_target_properties(swarmbox_python PROPERTIES OUTPUT_NAME _swarmbox
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/swarmbox)
target_link_libraries(swarmbox_python PRIVATE swarmbox_app swarmbox_warnings)
configure_file(swarmbox/__init__.py ${PROJECT_BINARY_DIR}/python/swarmbox/__init__.py COPYONLY)
install(TARGETS swarmbox_python LIBRARY DESTINATION ${SWARMBOX_PYTHON_DIR}/swarmbox)
install(FILES swarmbox/__init__.py DESTINATION ${SWARMBOX_PYTHON_DIR}/swarmbox)
