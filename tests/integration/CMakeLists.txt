# End-to-end checks of the graspsim executable, as a user runs it.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)

# Every shipped scene validates.
file(GLOB GRASPSIM_SCENES ${GRASPSIM_ASSET_DIR}/scenes/*.xml)
foreach(scene ${GRASPSIM_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME cli.validate.${name}
           COMMAND ${EXPECT} 0 "OK" -- $<TARGET_FILE:graspsim> validate ${scene})
endforeach()

# Each class of malformed scene: exit 2 and a message naming file, line and the problem.
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes)
function(bad_scene name line regex)
  add_test(NAME cli.validate_rejects.${name}
           COMMAND ${EXPECT} 2 "${name}.xml:${line}: .*${regex}" -- $<TARGET_FILE:graspsim> validate ${BAD}/${name}.xml)
endfunction()
bad_scene(malformed_xml 3 "malformed XML")
bad_scene(unknown_element 2 "unknown element <robot>")
bad_scene(unknown_attribute 2 "unknown attribute 'colour'")
bad_scene(bad_number 2 "expected a number, got '1,5'")
bad_scene(nan_number 2 "must be finite")
bad_scene(wrong_vector_length 2 "expected 3 numbers")
bad_scene(nonpositive_mass 3 "mass must be > 0")
bad_scene(inertia_not_pd 3 "not positive definite")
bad_scene(zero_size_geometry 3 "radius and length must be > 0")
bad_scene(negative_friction 2 "friction must be >= 0")
bad_scene(duplicate_name 3 "duplicate frame/body name 'a'")
bad_scene(dangling_reference 2 "unknown parent 'b'")
add_test(NAME cli.validate_rejects.include_cycle
         COMMAND ${EXPECT} 2 "include_cycle_b.xml:2: include cycle" -- $<TARGET_FILE:graspsim> validate ${BAD}/include_cycle_a.xml)
bad_scene(doctype_entity 2 "DOCTYPE")
bad_scene(broken_mesh 3 "broken_mesh.stl.*not finite")

# Hostile input: refused with exit 2 and one message naming file and line (docs/scene-format.md,
# "Limits"), where graspsim crashed, hung or read outside the scene's directories before.
bad_scene(duplicate_attribute 2 "<body> gives attribute 'density' more than once")
bad_scene(invalid_utf8 3 "invalid UTF-8 \\(byte 0xE9\\) at column 18")
bad_scene(deep_nesting 65 "nested 65 elements deep .*more than the limit 64")
bad_scene(include_outside 2 "include '/etc/passwd' resolves to '/etc/passwd', outside the directories")
bad_scene(mesh_outside 3 "mesh '.*wedge_mm.stl' resolves to '.*', outside the directories .*--allow-path")
add_test(NAME cli.validate_rejects.include_bomb
         COMMAND ${EXPECT} 2 "include_bomb/l[0-9].xml:[0-9]+: including '.*' goes past the 1000 includes" --
                 $<TARGET_FILE:graspsim> validate ${BAD}/include_bomb/l0.xml)
set_tests_properties(cli.validate_rejects.include_bomb PROPERTIES TIMEOUT 60)
set(MESHES ${CMAKE_CURRENT_SOURCE_DIR}/meshes)
add_test(NAME cli.validate_allow_path
         COMMAND ${EXPECT} 0 "OK" -- $<TARGET_FILE:graspsim> validate ${BAD}/mesh_outside.xml --allow-path ${MESHES})
add_test(NAME cli.validate_rejects.mesh_off_overclaim
         COMMAND ${EXPECT} 2 "mesh_off_overclaim.xml:3: mesh '.*off_overclaim.off': OFF header declares 8 vertices and 12 faces" --
                 $<TARGET_FILE:graspsim> validate ${BAD}/mesh_off_overclaim.xml --allow-path ${MESHES})
add_test(NAME cli.validate_rejects.mesh_collada_cycle
         COMMAND ${EXPECT} 2 "mesh_collada_cycle.xml:3: mesh '.*': Collada node 'self' instances itself" --
                 $<TARGET_FILE:graspsim> validate ${BAD}/mesh_collada_cycle.xml --allow-path ${MESHES})
add_test(NAME cli.plan_rejects_hostile_mesh
         COMMAND ${EXPECT} 2 "--mesh: mesh '.*off_overclaim.off': OFF header declares" -- $<TARGET_FILE:graspsim> plan
                 --mesh ${MESHES}/off_overclaim.off --out ${CMAKE_BINARY_DIR}/artifacts/plan_overclaim.json)

add_test(NAME cli.validate_missing_file COMMAND ${EXPECT} 2 "cannot open scene file" -- $<TARGET_FILE:graspsim> validate /nonexistent/scene.xml)
add_test(NAME cli.usage_error COMMAND ${EXPECT} 2 "" -- $<TARGET_FILE:graspsim> validate)
add_test(NAME cli.help COMMAND ${EXPECT} 0 "validate" -- $<TARGET_FILE:graspsim> --help)

# Trials and campaigns end to end (a few seconds each), on the engines this build has
# (GRASPSIM_BUILT_ENGINES, tests/CMakeLists.txt).
if("ode" IN_LIST GRASPSIM_BUILT_ENGINES)
  add_test(NAME cli.campaign_resume_and_jobs.ode
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_resume.sh $<TARGET_FILE:graspsim> ode)
  add_test(NAME cli.search_resume.ode COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_resume.sh $<TARGET_FILE:graspsim>)
  # Faults a campaign survives (campaign_faults.sh), and SIGKILLs at random moments (a short run of
  # scripts/campaign_kill_test.sh; the full 20 kills run by hand).
  foreach(scenario lock crash hang diskfull)
    add_test(NAME cli.campaign_faults.${scenario}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_faults.sh $<TARGET_FILE:graspsim> ${scenario})
    set_tests_properties(cli.campaign_faults.${scenario} PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
  add_test(NAME cli.campaign_kill_resume.ode
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/campaign_kill_test.sh $<TARGET_FILE:graspsim> 3 short 12)
  set_tests_properties(cli.campaign_kill_resume.ode PROPERTIES TIMEOUT 120)
endif()
add_test(NAME cli.run_bad_yaml_campaign
         COMMAND ${EXPECT} 2 "bad_campaign.yaml:4: .*malformed YAML" -- $<TARGET_FILE:graspsim> run
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_campaign.yaml --out ${CMAKE_BINARY_DIR}/artifacts/bad_campaign)
add_test(NAME cli.run_campaign_bad_field
         COMMAND ${EXPECT} 2 "control.b1: the weights apply to case 0 only" -- $<TARGET_FILE:graspsim> run
                 ${CMAKE_CURRENT_SOURCE_DIR}/weights_without_case0.yaml --out ${CMAKE_BINARY_DIR}/artifacts/bad_campaign2)
foreach(engine ode bullet)
  if(NOT engine IN_LIST GRASPSIM_BUILT_ENGINES)
    continue()
  endif()
  foreach(case 1 2)
    add_test(NAME cli.trial_block_succeeds.${engine}.case${case}
             COMMAND ${EXPECT} 0 "success" -- $<TARGET_FILE:graspsim> trial --object block --case ${case} --engine ${engine}
                     --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_block_${engine}_c${case})
  endforeach()
endforeach()
add_test(NAME cli.plan_any_mesh
         COMMAND ${EXPECT} 0 "chosen" -- $<TARGET_FILE:graspsim> plan --mesh ${CMAKE_CURRENT_SOURCE_DIR}/meshes/wedge_mm.stl
                 --scale 0.001 --out ${CMAKE_BINARY_DIR}/artifacts/plan_wedge.json)
add_test(NAME cli.trial_unknown_object COMMAND ${EXPECT} 2 "no database object 'unicorn'" -- $<TARGET_FILE:graspsim> trial --object unicorn --out /tmp/x)
# Without friction between hand and object the block must not be held, on both engines and in
# both cases (the table keeps its friction, so the fingers still meet the block where it stands).
foreach(engine ode bullet)
  if(NOT engine IN_LIST GRASPSIM_BUILT_ENGINES)
    continue()
  endif()
  foreach(case 1 2)
    add_test(NAME cli.trial_block_without_grip_friction_fails.${engine}.case${case}
             COMMAND ${EXPECT} 1 "object_(dropped|slipped)" -- $<TARGET_FILE:graspsim> trial --object block
                     --grip-friction 0 --case ${case} --engine ${engine} --no-report
                     --out ${CMAKE_BINARY_DIR}/artifacts/trial_block_mu0_${engine}_c${case})
  endforeach()
endforeach()
# With no friction anywhere (the table too) Bullet drops it as well. ODE in case 1 does not: the
# first finger pushes the block across the frictionless table into the hand, where it ends up
# wedged between the links (caged; force closure from the link contacts alone), so it is not tested.
if("bullet" IN_LIST GRASPSIM_BUILT_ENGINES)
  add_test(NAME cli.trial_block_without_friction_fails.bullet
           COMMAND ${EXPECT} 1 "object_(dropped|slipped)" -- $<TARGET_FILE:graspsim> trial --object block --friction 0
                   --engine bullet --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_block_mu0_bullet)
endif()

# Their result.json files are checked against the results schema (tests/results).
foreach(engine ode bullet)
  foreach(name trial_block_succeeds.${engine}.case1 trial_block_succeeds.${engine}.case2
               trial_block_without_grip_friction_fails.${engine}.case1 trial_block_without_grip_friction_fails.${engine}.case2
               trial_block_without_friction_fails.${engine})
    if(TEST cli.${name})
      set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP cli_trial_results)
    endif()
  endforeach()
endforeach()
