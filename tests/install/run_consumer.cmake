# cmake -P script: install, configure the consumer against the install, build it, run it.
file(REMOVE_RECURSE ${MMM_SCRATCH})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${MMM_BUILD_DIR} --prefix ${MMM_SCRATCH}/prefix)
# The libraries of a sanitized tree (the debug preset) are instrumented static archives, so the
# consumer must link the ASan/UBSan runtimes too, as any user of such a build would.
set(consumer_flags "")
if(MMM_SANITIZE)
  set(consumer_flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
                     -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
run(${CMAKE_COMMAND} -S ${MMM_CONSUMER_SOURCE} -B ${MMM_SCRATCH}/build -G ${MMM_GENERATOR}
    -DCMAKE_PREFIX_PATH=${MMM_SCRATCH}/prefix -DCMAKE_BUILD_TYPE=Release ${consumer_flags})
run(${CMAKE_COMMAND} --build ${MMM_SCRATCH}/build)
run(${MMM_SCRATCH}/build/consumer ${MMM_SCRATCH}/tri.obj)
message("${last_output}")
