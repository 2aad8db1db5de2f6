add_subdirectory(mmm)
if(MMM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
