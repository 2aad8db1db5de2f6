# cmake -P script: installs the build tree into a scratch prefix and configures find_package/
# against it with the developer warnings on. Fails on any warning, and on the note Debian's
# Imath config gives about a file that does not exist (its Python binding's library).
file(REMOVE_RECURSE ${MMM_SCRATCH})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${MMM_BUILD_DIR} --prefix ${MMM_SCRATCH}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${MMM_CONSUMER_SOURCE} -B ${MMM_SCRATCH}/build -G ${MMM_GENERATOR}
                        -DCMAKE_PREFIX_PATH=${MMM_SCRATCH}/prefix -Wdev -Wdeprecated
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring a find_package(mmm) project failed (${rc}):\n${all}")
endif()
foreach(bad "CMake Warning" "CMake Deprecation Warning" "does not exist")
  string(FIND "${all}" "${bad}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "find_package(mmm) printed \"${bad}\":\n${all}")
  endif()
endforeach()
message("find_package(mmm) configured a project linking every library with no warning")
