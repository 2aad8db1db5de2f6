# mmm_assimp: the one binary that links assimp (see mmm_assimp.h). Built beside the programs
# (bin/) so the build tree finds it, installed into lib/mmm where the installed programs look.
add_library(mmm_assimp MODULE mmm_assimp.cpp)
set_target_properties(mmm_assimp PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(mmm_assimp PRIVATE assimp::assimp mmm::build_flags)
# The loaders need the module at run time only; building any program that links them builds it.
add_dependencies(mmm_loaders mmm_assimp)
install(TARGETS mmm_assimp LIBRARY DESTINATION ${MMM_MODULE_INSTALL_SUBDIR})
