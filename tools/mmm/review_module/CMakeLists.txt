# mmm_review: the one binary that links cpp-httplib (see mmm_review.h). Built beside the programs
# (bin/) so the build tree finds it, installed into lib/mmm where the installed programs look.
add_library(mmm_review MODULE mmm_review.cpp)
set_target_properties(mmm_review PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(mmm_review PRIVATE PkgConfig::CPP_HTTPLIB mmm::build_flags)
install(TARGETS mmm_review LIBRARY DESTINATION ${MMM_MODULE_INSTALL_SUBDIR})
