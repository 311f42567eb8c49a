# Fuzz targets (docs/testing.md, "Fuzzing"). Each fuzz_<name>.cc defines LLVMFuzzerTestOneInput. With
# GRASPSIM_FUZZ (clang, scripts/fuzz.sh) each is a libFuzzer program; in any other build it links
# corpus_main.cc and runs once over its seeds and its past findings (regression/<name>/) as the
# test fuzz.<name>, so a finding that comes back fails CTest. Seeds come from the tests' and
# assets' own files, listed per target in a manifest (build/tests/fuzz/<name>.seeds) that both
# corpus_main and scripts/fuzz.sh read.
set(GRASPSIM_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(GRASPSIM_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests)

# graspsim_fuzz_target(<name> LIBS <libraries...> [SOURCES <more sources>] [CHOICES <ext...>]
#                      SEEDS <files or directories...>)
# CHOICES: the target's first input byte picks one of these (an extension); a seed file whose
# extension is among them is given that byte in front, so seeds are real files of each kind.
function(graspsim_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS;SOURCES;CHOICES;SEEDS" ${ARGN})
  set(manifest "choices:")
  foreach(c ${F_CHOICES})
    string(APPEND manifest " ${c}")
  endforeach()
  string(APPEND manifest "\n")
  foreach(s ${F_SEEDS})
    string(APPEND manifest "seed: ${s}\n")
  endforeach()
  string(APPEND manifest "raw: ${GRASPSIM_FUZZ_DIR}/regression/${name}\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.seeds "${manifest}")

  set(exe fuzz_${name})
  add_executable(${exe} fuzz_${name}.cc fuzz_input.cc ${F_SOURCES})
  target_link_libraries(${exe} PRIVATE ${F_LIBS} graspsim_warnings)
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${exe} PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  if(GRASPSIM_FUZZ)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${exe} PRIVATE corpus_main.cc)
    add_test(NAME fuzz.${name} COMMAND ${exe} --manifest ${CMAKE_CURRENT_BINARY_DIR}/${name}.seeds)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  add_dependencies(graspsim_fuzz_targets ${exe})
endfunction()

add_custom_target(graspsim_fuzz_targets)  # builds every fuzz target (scripts/fuzz.sh)

set(MESH_EXTS .stl .obj .ply .off .dae)
file(GLOB_RECURSE ASSET_SCENES ${GRASPSIM_ASSET_DIR}/*.xml)
file(GLOB_RECURSE ASSET_MESHES ${GRASPSIM_ASSET_DIR}/*.obj)
set(BAD_SCENES ${GRASPSIM_TESTS_DIR}/integration/bad_scenes)
set(TEST_MESHES ${GRASPSIM_TESTS_DIR}/integration/meshes ${BAD_SCENES}/broken_mesh.stl)

graspsim_fuzz_target(scene_xml LIBS graspsim_core SEEDS ${ASSET_SCENES} ${BAD_SCENES})
graspsim_fuzz_target(mesh_import LIBS graspsim_core CHOICES ${MESH_EXTS} SEEDS ${TEST_MESHES} ${ASSET_MESHES})
graspsim_fuzz_target(mesh_checks LIBS pugixml::pugixml CHOICES ${MESH_EXTS} SEEDS ${TEST_MESHES} ${ASSET_MESHES}
  SOURCES ${PROJECT_SOURCE_DIR}/core/io/mesh_importer/declared_sizes.cc ${PROJECT_SOURCE_DIR}/core/io/mesh_importer/collada_cycles.cc)
graspsim_fuzz_target(recording LIBS graspsim_core SEEDS ${GRASPSIM_FUZZ_DIR}/seeds/recording)
# The viewer's and the quality file's readers are compiled in from their sources, so fuzzing them
# does not wait for the whole grasp library.
set(VIEWER_SERVER ${PROJECT_SOURCE_DIR}/viewer/server)
graspsim_fuzz_target(viewer_request LIBS nlohmann_json::nlohmann_json SEEDS ${GRASPSIM_FUZZ_DIR}/seeds/viewer_request
  SOURCES ${VIEWER_SERVER}/request_head.cc ${VIEWER_SERVER}/request_policy.cc ${VIEWER_SERVER}/loopback.cc
          ${VIEWER_SERVER}/command_gate.cc)
graspsim_fuzz_target(contacts LIBS graspsim_core CHOICES .json .yaml SEEDS ${GRASPSIM_TESTS_DIR}/grasp/quality/fixtures
  SOURCES ${PROJECT_SOURCE_DIR}/grasp/quality/contacts_file.cc)
file(GLOB CAMPAIGN_FILES ${GRASPSIM_ASSET_DIR}/campaigns/*.yaml ${GRASPSIM_TESTS_DIR}/integration/*.yaml)
graspsim_fuzz_target(campaign LIBS graspsim_grasp CHOICES .yaml .json SEEDS ${CAMPAIGN_FILES})
