# Run by CTest: the shared library LIB must export exactly the public symbols,
# those matching ALLOWED (a regular expression), and every name in REQUIRED.
# Anything else (a C++ runtime template instance, an internal function) would
# become part of the ABI that applications can bind to by accident.
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${NM} -D --defined-only ${LIB}
                OUTPUT_VARIABLE listing RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${LIB}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(names "")
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F]* +[A-Za-z] +([^ ]+)$")
    set(name "${CMAKE_MATCH_1}")
    string(REGEX REPLACE "@.*" "" name "${name}")
    list(APPEND names "${name}")
    if(NOT name MATCHES "${ALLOWED}")
      message(SEND_ERROR "${LIB} exports ${name}, which is not public")
    endif()
  endif()
endforeach()
foreach(required IN LISTS REQUIRED)
  if(NOT required IN_LIST names)
    message(SEND_ERROR "${LIB} does not export ${required}")
  endif()
endforeach()
