# The glTF agreement test: Khronos glTF-Validator (npm `gltf-validator`, installed by
# tools/install-deps.sh into MMM_TEST_TOOLS) as the oracle for which files mmm must refuse and
# which it must draw (agreement.mjs; the deliberate differences are in exceptions.txt). Without
# Node.js or the validator the test is skipped, not failed.
set(MMM_TEST_TOOLS "/opt/mmm-test-tools" CACHE PATH "where install-deps.sh put npm test tools (gltf-validator)")
# The shared test models (Khronos and assimp glTF files) beside the repository, when present.
set(mmm_default_shared "")
foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/models ${PROJECT_SOURCE_DIR}/../../shared/models)
  if(mmm_default_shared STREQUAL "" AND IS_DIRECTORY ${candidate})
    get_filename_component(mmm_default_shared ${candidate} ABSOLUTE)
  endif()
endforeach()
set(MMM_SHARED_MODELS "${mmm_default_shared}" CACHE PATH "more glTF files for the agreement test (read only)")
find_program(MMM_NODE node)
set(mmm_validator ${MMM_TEST_TOOLS}/node_modules/gltf-validator)
set(mmm_folders ${PROJECT_SOURCE_DIR}/tests/data/gltf ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/gltf
    ${PROJECT_SOURCE_DIR}/golden/assets)
if(MMM_SHARED_MODELS)
  list(APPEND mmm_folders ${MMM_SHARED_MODELS})
endif()
if(MMM_NODE AND EXISTS ${mmm_validator}/package.json)
  add_test(NAME gltf_validator_agreement
           COMMAND ${MMM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/agreement.mjs ${mmm_validator} $<TARGET_FILE:mmm>
                   ${CMAKE_CURRENT_SOURCE_DIR}/exceptions.txt ${CMAKE_CURRENT_BINARY_DIR}/out ${mmm_folders})
else()
  add_test(NAME gltf_validator_agreement COMMAND ${CMAKE_COMMAND} -E echo "gltf-validator not installed (tools/install-deps.sh)")
  set_tests_properties(gltf_validator_agreement PROPERTIES SKIP_REGULAR_EXPRESSION "not installed")
endif()
set_tests_properties(gltf_validator_agreement PROPERTIES LABELS "gltf;validator")
