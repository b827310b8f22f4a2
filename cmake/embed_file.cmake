# Wraps one text file into a C++ header holding it as a raw string literal, so the binary
# carries its shaders and runs from any directory. Run as: cmake -DIN=… -DOUT=… -DNAME=… -P embed_file.cmake
file(READ "${IN}" content)
string(FIND "${content}" ")phonglab\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )phonglab\"")
endif()
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by cmake/embed_file.cmake; do not edit.\n#pragma once\n"
  "inline constexpr const char* ${NAME} = R\"phonglab(${content})phonglab\";\n")
file(RENAME "${OUT}.tmp" "${OUT}")
