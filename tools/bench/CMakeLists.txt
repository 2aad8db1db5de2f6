# Benchmarks: never tests, never gate CI. Each prints the peer or bound it is measured against
# in the same run (memcpy for the morph, tinyobjloader for the loader, Mesa for the raster).
find_package(benchmark REQUIRED)
foreach(name loaders morph raster)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_${name}.cpp)
    add_executable(bench_${name} bench_${name}.cpp)
    target_link_libraries(bench_${name} PRIVATE mmm::${name} mmm::build_flags benchmark::benchmark)
  endif()
endforeach()
if(TARGET bench_loaders)
  find_package(tinyobjloader QUIET)
  if(tinyobjloader_FOUND)
    target_link_libraries(bench_loaders PRIVATE tinyobjloader::tinyobjloader)
    target_compile_definitions(bench_loaders PRIVATE MMM_HAVE_TINYOBJLOADER=1)
    # The whole-process peer of `mmm info` (tools/bench/edges.sh).
    add_executable(peer-tinyobj-load peer_tinyobj_load.cpp)
    target_link_libraries(peer-tinyobj-load PRIVATE tinyobjloader::tinyobjloader)
  endif()
endif()
# bench_raster times Mesa's llvmpipe and softpipe on the same scenes in the same run when the
# Mesa cross-check library (tests/conformance) is part of the build.
if(TARGET bench_raster)
  target_link_libraries(bench_raster PRIVATE $<TARGET_NAME_IF_EXISTS:mmm_osmesa>)
endif()
# bench_floats times the loader's internal float fast path (loaders/src/io/float_parse.hpp).
if(TARGET mmm_loaders)
  add_executable(bench_floats bench_floats.cpp)
  target_include_directories(bench_floats PRIVATE ${PROJECT_SOURCE_DIR}/loaders/src)
  target_link_libraries(bench_floats PRIVATE mmm::loaders mmm::build_flags benchmark::benchmark)
endif()
# The whole-process fast_obj peer of `mmm info` (tools/bench/loader_memory.sh). Debian does not
# package fast_obj and the build never downloads: give a folder holding its fast_obj.h and
# fast_obj.c (a checkout of its repository) as -DMMM_FAST_OBJ_DIR=...; without it the peer is
# not built and the script says so.
set(MMM_FAST_OBJ_DIR "" CACHE PATH "a folder with fast_obj.h and fast_obj.c, for the benchmark peer peer-fast-obj-load")
if(MMM_FAST_OBJ_DIR AND EXISTS ${MMM_FAST_OBJ_DIR}/fast_obj.c AND EXISTS ${MMM_FAST_OBJ_DIR}/fast_obj.h)
  # fast_obj.c only defines FAST_OBJ_IMPLEMENTATION and includes the header, which is also valid
  # C++: the peer program does the same, so the project stays C++ only.
  add_executable(peer-fast-obj-load peer_fast_obj_load.cpp)
  target_include_directories(peer-fast-obj-load PRIVATE ${MMM_FAST_OBJ_DIR})
elseif(MMM_FAST_OBJ_DIR)
  message(WARNING "MMM_FAST_OBJ_DIR=${MMM_FAST_OBJ_DIR} holds no fast_obj.h and fast_obj.c: peer-fast-obj-load is not built")
endif()
# bench_png times imageio's PNG writers (tools/bench/png.sh).
if(TARGET mmm_imageio)
  add_executable(bench_png bench_png.cpp)
  target_include_directories(bench_png PRIVATE ${PROJECT_SOURCE_DIR}/imageio/src)
  find_package(ZLIB REQUIRED)
  target_link_libraries(bench_png PRIVATE mmm::imageio ZLIB::ZLIB mmm::build_flags)
  # libdeflate (Debian's libdeflate-dev, the bench/test group of tools/install-deps.sh) is the
  # peer it measures zlib against; without it those lines are left out.
  find_path(MMM_LIBDEFLATE_INCLUDE libdeflate.h)
  find_library(MMM_LIBDEFLATE_LIBRARY deflate)
  if(MMM_LIBDEFLATE_INCLUDE AND MMM_LIBDEFLATE_LIBRARY)
    target_include_directories(bench_png PRIVATE ${MMM_LIBDEFLATE_INCLUDE})
    target_link_libraries(bench_png PRIVATE ${MMM_LIBDEFLATE_LIBRARY})
    target_compile_definitions(bench_png PRIVATE MMM_BENCH_LIBDEFLATE=1)
  endif()
endif()
