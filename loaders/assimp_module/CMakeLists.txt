# mmm_assimp: the one code that links assimp (mmm_assimp.h), and mmm-assimp-read, the program
# that runs it in a process of its own under caps and writes the scene to a pipe
# (assimp_wire.hpp). Built beside the programs (bin/) so the build tree finds it, installed into
# lib/mmm where the installed programs look. The fuzz target compiles mmm_assimp.cpp itself.
# pugixml reads a Collada file's morph controllers (collada_morph.cpp), which assimp 5.2 drops.
find_package(pugixml REQUIRED)
add_library(mmm_assimp STATIC mmm_assimp.cpp collada_morph.cpp)
target_link_libraries(mmm_assimp PUBLIC assimp::assimp PRIVATE pugixml::pugixml mmm::build_flags)
add_executable(mmm-assimp-read mmm_assimp_read.cpp assimp_wire.cpp)
target_link_libraries(mmm-assimp-read PRIVATE mmm_assimp mmm::build_flags)
# The loaders need the reader at run time only; building any program that links them builds it.
add_dependencies(mmm_loaders mmm-assimp-read)
install(TARGETS mmm-assimp-read RUNTIME DESTINATION ${MMM_MODULE_INSTALL_SUBDIR})
