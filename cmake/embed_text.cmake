# Turns a text file into a C++ raw string constant (the replay page's template):
#   cmake -DIN=page.html -DOUT=page.inc -DNAME=kReplayPage -P embed_text.cmake
file(READ "${IN}" text)
string(FIND "${text}" ")swarmbox_text\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw string delimiter )swarmbox_text\"")
endif()
file(WRITE "${OUT}.new" "// Generated from ${IN} by cmake/embed_text.cmake; edit that file.\n"
  "constexpr char ${NAME}[] = R\"swarmbox_text(${text})swarmbox_text\";\n")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
