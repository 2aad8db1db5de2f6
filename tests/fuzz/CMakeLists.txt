# Fuzzing of the OBJ and MTL parsers and of the scene file reader.
#  - Always: fuzz_corpus_tests replays tests/fuzz/corpus/{obj,mtl}/* through the same checks as
#    the fuzz targets (fuzz_check.hpp), so every input that once broke a parser stays a test.
#  - MMM_FUZZ=ON with clang: fuzz_obj and fuzz_mtl, libFuzzer + ASan + UBSan, built from the
#    parser sources directly so the sanitizers and coverage reach into them. Run for example:
#      build/bin/fuzz_obj -max_total_time=300 -max_len=4096 tests/fuzz/corpus/obj tests/data/loaders
#    and copy each crash-* file it writes into corpus/obj (or corpus/mtl).
#  - fuzz_scene / fuzz_scene_corpus_tests: the same for the scene file reader, with corpus/scene
#    (checks in fuzz_scene_check.hpp; keys and enum values in scene.dict).
#  - fuzz_pic / fuzz_pic_corpus_tests: the same for the Softimage PIC decoder, with corpus/pic
#    (checks in fuzz_pic_check.hpp).
#  - fuzz_md2, fuzz_md3, fuzz_mdl, fuzz_pcx / fuzz_md2_corpus_tests: the same for the MD2, MD3 and
#    MDL readers and the PCX decoder, with corpus/md2, corpus/md3, corpus/mdl and corpus/pcx (checks
#    in fuzz_md2_check.hpp, fuzz_md3_check.hpp and fuzz_mdl_check.hpp; MD2 and PCX seeds written by
#    make_md2_pcx_seeds.py, MDL seeds by make_mdl_seeds.py, MD3 seeds: the watercan model and the
#    loaders tests' rising box).
#  - fuzz_png, fuzz_exr / fuzz_image_corpus_tests: the same for the PNG (libpng) and OpenEXR
#    codecs, with corpus/png and corpus/exr (checks in fuzz_image_check.hpp; seeds written by
#    make_image_seeds.py).
#  - fuzz_assimp: the same for the assimp front door (read_assimp with the reader's work done in
#    the fuzzing process; the first byte picks the extension), with corpus/assimp (checks in
#    fuzz_assimp_check.hpp); fuzz_assimp_wire: the reader process's reply, read back, with
#    corpus/assimp_wire (fuzz_assimp_wire_check.hpp).
#  - fuzz_gltf: the same for the glTF reader, text and GLB, with corpus/gltf (checks in
#    fuzz_gltf_check.hpp; seeds written by make_gltf_seeds.py), replayed by fuzz_corpus_tests.
add_executable(fuzz_corpus_tests corpus_replay_test.cpp gltf_corpus_replay_test.cpp)
if(TARGET mmm_assimp)  # the assimp front door and the reader's reply, where the reader is built
  target_sources(fuzz_corpus_tests PRIVATE assimp_corpus_replay_test.cpp collada_morph_corpus_replay_test.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/assimp_module/collada_morph.cpp)
  target_include_directories(fuzz_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/loaders/src ${PROJECT_SOURCE_DIR}/loaders/assimp_module)
  find_package(assimp CONFIG REQUIRED)
  find_package(pugixml REQUIRED)
  target_link_libraries(fuzz_corpus_tests PRIVATE assimp::assimp pugixml::pugixml)
endif()
target_compile_definitions(fuzz_corpus_tests PRIVATE MMM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(fuzz_corpus_tests PRIVATE mmm::loaders mmm::build_flags GTest::gtest_main)
target_include_directories(fuzz_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/loaders/src)  # the parallel parse's tuning
gtest_discover_tests(fuzz_corpus_tests)

# The scene file reader (scene/src/scene_json.cpp): corpus/scene holds the golden scenes as seeds
# (seed-<golden scene>.json) and every input that once broke the reader.
add_executable(fuzz_scene_corpus_tests scene_corpus_replay_test.cpp)
target_compile_definitions(fuzz_scene_corpus_tests PRIVATE MMM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(fuzz_scene_corpus_tests PRIVATE mmm::scene mmm::build_flags GTest::gtest_main)
gtest_discover_tests(fuzz_scene_corpus_tests)

# mmm's own Softimage PIC decoder (imageio/src/softimage_pic.cpp): corpus/pic holds the decoder's
# test files as seeds (seed-*.pic) and every input that once broke it.
add_executable(fuzz_pic_corpus_tests pic_corpus_replay_test.cpp)
target_compile_definitions(fuzz_pic_corpus_tests PRIVATE MMM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_include_directories(fuzz_pic_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/imageio/src)
target_link_libraries(fuzz_pic_corpus_tests PRIVATE mmm::loaders mmm::build_flags GTest::gtest_main)
gtest_discover_tests(fuzz_pic_corpus_tests)

# The MD2, MD3 and MDL readers and the PCX decoder (loaders/src/md2, md3, mdl, imageio/src/pcx.cpp),
# from memory.
add_executable(fuzz_md2_corpus_tests md2_corpus_replay_test.cpp)
target_compile_definitions(fuzz_md2_corpus_tests PRIVATE MMM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_include_directories(fuzz_md2_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/loaders/src ${PROJECT_SOURCE_DIR}/imageio/src
                           ${PROJECT_SOURCE_DIR}/tests/loaders)
target_link_libraries(fuzz_md2_corpus_tests PRIVATE mmm::loaders mmm::build_flags GTest::gtest_main)
gtest_discover_tests(fuzz_md2_corpus_tests)

# The PNG and OpenEXR codecs (imageio/src/png_codec.cpp, exr_codec.cpp), from memory.
add_executable(fuzz_image_corpus_tests image_corpus_replay_test.cpp)
target_compile_definitions(fuzz_image_corpus_tests PRIVATE MMM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_include_directories(fuzz_image_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/imageio/src)
target_link_libraries(fuzz_image_corpus_tests PRIVATE mmm::loaders mmm::build_flags GTest::gtest_main)
gtest_discover_tests(fuzz_image_corpus_tests)

if(MMM_FUZZ)
  # The instrumented targets compile the sources they fuzz themselves, so they see every
  # library's headers, the internal ones too.
  set(MMM_FUZZ_INCLUDES ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_BINARY_DIR}/core/include
      ${PROJECT_SOURCE_DIR}/imageio/include ${PROJECT_SOURCE_DIR}/imageio/src
      ${PROJECT_SOURCE_DIR}/loaders/include ${PROJECT_SOURCE_DIR}/loaders/src)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MMM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(parser_sources core/src/diagnostics.cpp core/src/file_io.cpp core/src/input_file.cpp core/src/huge_pages.cpp
      loaders/src/io/mesh_build.cpp loaders/src/obj/mtl_reader.cpp
      loaders/src/obj/obj_reader.cpp loaders/src/obj/obj_chunks.cpp loaders/src/obj/obj_writer.cpp
      loaders/src/obj/polygon.cpp
      loaders/src/io/scratch_arena.cpp loaders/src/io/line_cursor.cpp
      loaders/src/io/float_parse.cpp loaders/src/io/text_check.cpp
      core/src/text_position.cpp loaders/src/io/asset_path.cpp loaders/src/io/case_variants.cpp
      loaders/src/io/float_chars.cpp loaders/src/io/primitives.cpp)
  list(TRANSFORM parser_sources PREPEND ${PROJECT_SOURCE_DIR}/)
  foreach(target fuzz_obj fuzz_mtl)
    add_executable(${target} ${target}.cpp ${parser_sources})
    target_include_directories(${target} PRIVATE ${MMM_FUZZ_INCLUDES})
    target_link_libraries(${target} PRIVATE glm::glm mmm::build_flags)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  # fuzz_scene: the reader alone, instrumented: scene_json.cpp (with the animation source it
  # builds, animation_source.cpp) needs only nlohmann-json, its
  # position helper (json_positions.cpp), the diagnostics and morph's sample_keys
  # (mmm/scene/spec.hpp is types with inline defaults).
  #   build/bin/fuzz_scene -max_total_time=300 -max_len=8192 -dict=tests/fuzz/scene.dict SCRATCH tests/fuzz/corpus/scene
  find_package(nlohmann_json REQUIRED)
  add_executable(fuzz_scene fuzz_scene.cpp ${PROJECT_SOURCE_DIR}/scene/src/scene_json.cpp
                 ${PROJECT_SOURCE_DIR}/scene/src/animation_source.cpp
                 ${PROJECT_SOURCE_DIR}/scene/src/json_positions.cpp
                 ${PROJECT_SOURCE_DIR}/core/src/diagnostics.cpp ${PROJECT_SOURCE_DIR}/core/src/text_position.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/src/io/json_bounds.cpp
                 ${PROJECT_SOURCE_DIR}/morph/src/keyframes.cpp)
  target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/scene/include ${PROJECT_SOURCE_DIR}/scene/internal
                             ${MMM_FUZZ_INCLUDES}
                             ${PROJECT_SOURCE_DIR}/morph/include ${PROJECT_SOURCE_DIR}/raster/include)
  target_link_libraries(fuzz_scene PRIVATE glm::glm nlohmann_json::nlohmann_json mmm::build_flags)
  target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
  # fuzz_pic: the decoder alone, instrumented.
  #   build/bin/fuzz_pic -max_total_time=300 -max_len=4096 SCRATCH tests/fuzz/corpus/pic
  add_executable(fuzz_pic fuzz_pic.cpp ${PROJECT_SOURCE_DIR}/imageio/src/softimage_pic.cpp)
  target_include_directories(fuzz_pic PRIVATE ${MMM_FUZZ_INCLUDES})
  target_link_libraries(fuzz_pic PRIVATE mmm::build_flags)
  target_compile_options(fuzz_pic PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
  target_link_options(fuzz_pic PRIVATE -fsanitize=fuzzer,address,undefined)
  # fuzz_md2: the reader with the mesh builder it shares with the OBJ reader; fuzz_pcx: the decoder.
  #   build/bin/fuzz_md2 -max_total_time=300 -max_len=4096 SCRATCH tests/fuzz/corpus/md2
  add_executable(fuzz_md2 fuzz_md2.cpp ${parser_sources} ${PROJECT_SOURCE_DIR}/loaders/src/md2/md2_reader.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/src/md2/md2_normals.cpp ${PROJECT_SOURCE_DIR}/loaders/src/io/skin_lookup.cpp)
  # fuzz_md3: the MD3 reader (which shares the MD2 reader's animation grouping and skin lookup).
  #   build/bin/fuzz_md3 -max_total_time=300 -max_len=4096 SCRATCH tests/fuzz/corpus/md3
  add_executable(fuzz_md3 fuzz_md3.cpp ${parser_sources} ${PROJECT_SOURCE_DIR}/loaders/src/md2/md2_reader.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/src/md2/md2_normals.cpp ${PROJECT_SOURCE_DIR}/loaders/src/md3/md3_reader.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/src/io/skin_lookup.cpp)
  # fuzz_mdl: the Quake I MDL reader (which shares MD2's normal table and animation grouping).
  #   build/bin/fuzz_mdl -max_total_time=300 -max_len=4096 SCRATCH tests/fuzz/corpus/mdl
  add_executable(fuzz_mdl fuzz_mdl.cpp ${parser_sources} ${PROJECT_SOURCE_DIR}/loaders/src/md2/md2_reader.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/src/md2/md2_normals.cpp ${PROJECT_SOURCE_DIR}/loaders/src/mdl/mdl_reader.cpp
                 ${PROJECT_SOURCE_DIR}/loaders/src/io/skin_lookup.cpp)
  add_executable(fuzz_pcx fuzz_pcx.cpp ${PROJECT_SOURCE_DIR}/imageio/src/pcx.cpp)
  foreach(target fuzz_md2 fuzz_md3 fuzz_mdl fuzz_pcx)
    target_include_directories(${target} PRIVATE ${MMM_FUZZ_INCLUDES})
    target_link_libraries(${target} PRIVATE glm::glm mmm::build_flags)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  # fuzz_png, fuzz_exr: one codec each, instrumented with the library it wraps linked as is.
  #   build/bin/fuzz_png -max_total_time=300 -max_len=4096 SCRATCH tests/fuzz/corpus/png
  find_package(PNG REQUIRED)
  find_package(OpenEXR 3 REQUIRED CONFIG)
  # The codec writes through the banded encoder and core's atomic output: both are compiled in.
  add_executable(fuzz_png fuzz_png.cpp ${PROJECT_SOURCE_DIR}/imageio/src/png_codec.cpp
                 ${PROJECT_SOURCE_DIR}/imageio/src/png_bands.cpp ${PROJECT_SOURCE_DIR}/core/src/output_file.cpp
                 ${PROJECT_SOURCE_DIR}/core/src/input_file.cpp ${PROJECT_SOURCE_DIR}/core/src/file_io.cpp)
  target_link_libraries(fuzz_png PRIVATE PNG::PNG)
  add_executable(fuzz_exr fuzz_exr.cpp ${PROJECT_SOURCE_DIR}/imageio/src/exr_codec.cpp)
  target_link_libraries(fuzz_exr PRIVATE OpenEXR::OpenEXR)
  foreach(target fuzz_png fuzz_exr)
    target_include_directories(${target} PRIVATE ${MMM_FUZZ_INCLUDES})
    target_link_libraries(${target} PRIVATE glm::glm mmm::build_flags)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  # fuzz_gltf: the glTF reader and tinygltf (whose implementation gltf_reader.cpp compiles), instrumented.
  #   build/bin/fuzz_gltf -max_total_time=300 -max_len=16384 SCRATCH tests/fuzz/corpus/gltf
  find_package(TinyGLTF REQUIRED CONFIG)
  set(gltf_sources core/src/diagnostics.cpp core/src/file_io.cpp core/src/input_file.cpp
      loaders/src/io/json_bounds.cpp loaders/src/io/line_cursor.cpp loaders/src/io/float_parse.cpp
      loaders/src/io/text_check.cpp
      loaders/src/gltf/gltf_reader.cpp loaders/src/gltf/gltf_accessor.cpp
      loaders/src/gltf/gltf_model.cpp loaders/src/gltf/gltf_mesh.cpp
      loaders/src/gltf/gltf_animation_read.cpp loaders/src/gltf/gltf_eval.cpp loaders/src/gltf/gltf_lines.cpp
      loaders/src/io/primitives.cpp
      loaders/src/gltf/gltf_references.cpp loaders/src/gltf/gltf_schema.cpp loaders/src/gltf/json_locate.cpp
      loaders/src/io/asset_path.cpp loaders/src/io/float_chars.cpp loaders/src/io/case_variants.cpp
      core/src/text_position.cpp)
  list(TRANSFORM gltf_sources PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(fuzz_gltf fuzz_gltf.cpp ${gltf_sources})
  target_include_directories(fuzz_gltf PRIVATE ${MMM_FUZZ_INCLUDES})
  get_target_property(fuzz_tinygltf_include TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(fuzz_gltf SYSTEM PRIVATE ${fuzz_tinygltf_include})
  target_link_libraries(fuzz_gltf PRIVATE glm::glm nlohmann_json::nlohmann_json mmm::build_flags)
  target_compile_options(fuzz_gltf PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
  target_link_options(fuzz_gltf PRIVATE -fsanitize=fuzzer,address,undefined)
  # fuzz_assimp: the assimp front door (read_assimp's checks and conversion, and the wire between
  # the reader process and mmm), with mmm_assimp_read compiled in and called in this process, so
  # mmm's side of the reader is instrumented; assimp is linked as it is: its crashes and hangs
  # show, its silent memory errors do not.
  #   build/bin/fuzz_assimp -max_total_time=300 -max_len=16384 -detect_leaks=0 SCRATCH tests/fuzz/corpus/assimp
  # (assimp leaks on some files it refuses: in libassimp, not in mmm; tests/fuzz/campaign.sh runs it
  # in fork mode, since assimp runs out of memory on some inputs.)
  # fuzz_assimp_wire: the reply reader alone (assimp_wire.cpp) and the conversion of what it
  # accepts, on bytes that claim to be a reply (corpus/assimp_wire, make_assimp_wire_seeds.sh).
  #   build/bin/fuzz_assimp_wire -max_total_time=300 -max_len=16384 SCRATCH tests/fuzz/corpus/assimp_wire
  if(TARGET mmm_assimp)
    find_package(assimp CONFIG REQUIRED)
    set(assimp_front_door ${PROJECT_SOURCE_DIR}/loaders/src/assimp/assimp_reader.cpp ${PROJECT_SOURCE_DIR}/loaders/assimp_module/assimp_wire.cpp)
    add_executable(fuzz_assimp fuzz_assimp.cpp ${parser_sources} ${assimp_front_door}
                   ${PROJECT_SOURCE_DIR}/loaders/src/assimp/assimp_process.cpp ${PROJECT_SOURCE_DIR}/loaders/assimp_module/mmm_assimp.cpp
                   ${PROJECT_SOURCE_DIR}/loaders/assimp_module/collada_morph.cpp ${PROJECT_SOURCE_DIR}/core/src/module.cpp)
    target_compile_definitions(fuzz_assimp PRIVATE MMM_MODULE_DIR_FROM_BINDIR="." MMM_MODULE_INSTALL_DIR="${CMAKE_BINARY_DIR}/bin")
    find_package(pugixml REQUIRED)
    target_link_libraries(fuzz_assimp PRIVATE assimp::assimp pugixml::pugixml)
    add_executable(fuzz_assimp_wire fuzz_assimp_wire.cpp ${parser_sources} ${assimp_front_door}
                   ${PROJECT_SOURCE_DIR}/loaders/src/assimp/assimp_process_absent.cpp)
    # fuzz_collada_morph: the reader's first pass over a Collada file's morph controllers, without
    # assimp (fuzz_collada_morph.cpp says what it checks), on corpus/collada_morph.
    add_executable(fuzz_collada_morph fuzz_collada_morph.cpp ${PROJECT_SOURCE_DIR}/loaders/assimp_module/collada_morph.cpp)
    target_link_libraries(fuzz_collada_morph PRIVATE assimp::assimp pugixml::pugixml)
    foreach(target fuzz_assimp fuzz_assimp_wire fuzz_collada_morph)
      target_include_directories(${target} PRIVATE ${MMM_FUZZ_INCLUDES} ${PROJECT_SOURCE_DIR}/loaders/assimp_module)
      target_link_libraries(${target} PRIVATE glm::glm mmm::build_flags)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
      target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    endforeach()
  endif()
  # A core::bounded run in CTest (fuzz builds only): 60 s each, from the corpus and the real test files.
  # A scratch corpus folder keeps the checked-in corpus unchanged.
  foreach(kind obj mtl scene pic png exr md2 md3 mdl pcx gltf)
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_${kind})
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME fuzz_${kind}_60s
      COMMAND fuzz_${kind} -max_total_time=60 -max_len=4096 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
              ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind})
    set_tests_properties(fuzz_${kind}_60s PROPERTIES TIMEOUT 120 LABELS fuzz)
  endforeach()
endif()
