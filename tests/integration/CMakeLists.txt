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
bad_scene(sensor_bad_rate 3 "sensor 'ranger': rate must be finite and > 0")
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

# Mesh imports remembered on disk across processes: hits, damaged entries, off (core/io/mesh_cache.h).
add_test(NAME cli.mesh_cache COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_cache.sh $<TARGET_FILE:graspsim>
                                     ${CMAKE_BINARY_DIR}/artifacts/mesh_cache)

add_test(NAME cli.validate_missing_file COMMAND ${EXPECT} 2 "cannot open scene file" -- $<TARGET_FILE:graspsim> validate /nonexistent/scene.xml)
add_test(NAME cli.usage_error COMMAND ${EXPECT} 2 "" -- $<TARGET_FILE:graspsim> validate)
add_test(NAME cli.help COMMAND ${EXPECT} 0 "validate" -- $<TARGET_FILE:graspsim> --help)

# Trials and campaigns end to end (a few seconds each), on the engines this build has
# (GRASPSIM_BUILT_ENGINES, tests/CMakeLists.txt).
if("ode" IN_LIST GRASPSIM_BUILT_ENGINES)
  add_test(NAME cli.campaign_resume_and_jobs.ode
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_resume.sh $<TARGET_FILE:graspsim> ode)
  # `run --shard I/N` + `graspsim merge` == the unsharded run (docs/campaign-format.md, "Shards").
  add_test(NAME cli.campaign_shard_merge.ode
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_shard.sh $<TARGET_FILE:graspsim> ode)
  set_tests_properties(cli.campaign_shard_merge.ode PROPERTIES TIMEOUT 900)
  # The same through scripts/slurm_campaign.sh on a one-node Slurm the test starts and stops itself
  # (skipped, exit 77, where it cannot: not root, or no slurm-wlm).
  add_test(NAME cli.slurm_campaign.ode
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign.sh $<TARGET_FILE:graspsim> ode ${CMAKE_BINARY_DIR}/slurm_test)
  set_tests_properties(cli.slurm_campaign.ode PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  add_test(NAME cli.search_resume.ode COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_resume.sh $<TARGET_FILE:graspsim>)
  add_test(NAME cli.trial_damaged_mesh.ode COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_intake.sh $<TARGET_FILE:graspsim> ode)
  add_test(NAME cli.replay.ode COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh $<TARGET_FILE:graspsim> ode)
  # Faults a campaign survives (campaign_faults.sh), and SIGKILLs at random moments (a short run of
  # scripts/campaign_kill_test.sh; the full 20 kills run by hand).
  foreach(scenario lock crash hang diskfull)
    add_test(NAME cli.campaign_faults.${scenario}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_faults.sh $<TARGET_FILE:graspsim> ${scenario})
    set_tests_properties(cli.campaign_faults.${scenario} PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
  # Engines side by side: one trial on every engine built, planned once alike, compared.
  add_test(NAME cli.campaign_engines
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_engines.sh $<TARGET_FILE:graspsim> ${GRASPSIM_BUILT_ENGINES})
  set_tests_properties(cli.campaign_engines PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED")
  add_test(NAME cli.campaign_kill_resume.ode
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/campaign_kill_test.sh $<TARGET_FILE:graspsim> 3 short)
  set_tests_properties(cli.campaign_kill_resume.ode PROPERTIES TIMEOUT 300)
endif()
# `trial --config` and `plan --config` read planner keys through one reader; a bad value names the file and field.
foreach(command trial plan)
  add_test(NAME cli.${command}_bad_planner_config
           COMMAND ${EXPECT} 2 "bad_planner.json: volume: expected \"prism\" or \"view_cone\"" -- $<TARGET_FILE:graspsim>
                   ${command} --object block --config ${CMAKE_CURRENT_SOURCE_DIR}/bad_planner.json
                   --out ${CMAKE_BINARY_DIR}/artifacts/bad_planner_${command})
endforeach()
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
# Height from depth (docs/approach-objective.md, "Heights"): the 23 cm snack can standing up
# (support 1) is grasped when the planner measures its top in the depth image; blind, with the
# full-size set's zmax = 25 cm, no approach is free of the volume.
if("ode" IN_LIST GRASPSIM_BUILT_ENGINES)
  add_test(NAME cli.trial_tall_object_depth_succeeds.ode
           COMMAND ${EXPECT} 0 "success" -- $<TARGET_FILE:graspsim> trial --object snack_can --support 1 --engine ode
                   --height-source depth --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_snack_can_depth)
  add_test(NAME cli.trial_tall_object_blind_no_approach.ode
           COMMAND ${EXPECT} 1 "no_approach" -- $<TARGET_FILE:graspsim> trial --object snack_can --support 1 --engine ode
                   --height-source blind --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_snack_can_blind)
endif()
add_test(NAME cli.plan_any_mesh
         COMMAND ${EXPECT} 0 "chosen" -- $<TARGET_FILE:graspsim> plan --mesh ${CMAKE_CURRENT_SOURCE_DIR}/meshes/wedge_mm.stl
                 --scale 0.001 --out ${CMAKE_BINARY_DIR}/artifacts/plan_wedge.json)
# Mesh intake (docs/scene-format.md): an open mesh's inertia from its hull, said by validate; --fit
# and --scale exclusive; an unusable mesh is one message.
add_test(NAME cli.validate_open_mesh_uses_hull
         COMMAND ${EXPECT} 0 "body 'box': shell: inertia from the convex hull: 8 boundary edges" -- $<TARGET_FILE:graspsim>
                 validate ${CMAKE_CURRENT_SOURCE_DIR}/mesh_scenes/open_box.xml --allow-path ${MESHES})
add_test(NAME cli.plan_fit_excludes_scale
         COMMAND ${EXPECT} 2 "excludes" -- $<TARGET_FILE:graspsim> plan --mesh ${MESHES}/wedge_mm.stl --scale 0.001 --fit 0.1
                 --out ${CMAKE_BINARY_DIR}/artifacts/plan_fit.json)
# (the plan may find no approach for a 40 cm wide box: only the warning is checked)
add_test(NAME cli.plan_warns_when_too_wide_for_the_hand
         COMMAND bash -c "\"$0\" plan --mesh \"$1\" --scale 0.01 --out \"$2\" 2>&1 | grep -E 'warning: mesh .*wider than the SDH opens'"
                 $<TARGET_FILE:graspsim> ${MESHES}/box_open_top_mm.off ${CMAKE_BINARY_DIR}/artifacts/plan_wide.json)
add_test(NAME cli.trial_unknown_object COMMAND ${EXPECT} 2 "no database or foreign object 'unicorn'.*block.*duck" -- $<TARGET_FILE:graspsim> trial --object unicorn --out /tmp/x)
# A foreign object (assets/objects/foreign/) by name, like a database one.
add_test(NAME cli.plan_foreign_object
         COMMAND ${EXPECT} 0 "planned 'cgal_sphere' \\(support 0\\)" -- $<TARGET_FILE:graspsim> plan --object cgal_sphere
                 --out ${CMAKE_BINARY_DIR}/artifacts/plan_cgal_sphere.json)
# A placement that puts the object off the table, or out of the camera's view, is refused with the reason.
add_test(NAME cli.trial_placement_off_table COMMAND ${EXPECT} 2 "x 0.5 m.*off the table top" -- $<TARGET_FILE:graspsim> trial
         --object block --x 0.5 --engine ode --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_off_table)
add_test(NAME cli.trial_placement_out_of_view COMMAND ${EXPECT} 2 "outside the camera's image" -- $<TARGET_FILE:graspsim> trial
         --object block --y 0.30 --engine ode --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_out_of_view)
# Without friction between hand and object the block must not be held, on both engines and in
# both cases (the table keeps its friction, so the fingers still meet the block where it stands).
foreach(engine ode bullet)
  if(NOT engine IN_LIST GRASPSIM_BUILT_ENGINES)
    continue()
  endif()
  foreach(case 1 2)
    # ODE, case 1: the fingers keep closing after the touch (no tactile data) until every joint is
    # blocked; their tips end under the block's 45-degree bottom chamfers, whose contact normals
    # carry it without friction (11 frictionless contacts, lifted 100 mm, slip 0.008 mm; no force
    # closure: the origin is on the wrench hull's boundary). Held by geometry, so not tested there.
    if(engine STREQUAL "ode" AND case EQUAL 1)
      continue()
    endif()
    add_test(NAME cli.trial_block_without_grip_friction_fails.${engine}.case${case}
             COMMAND ${EXPECT} 1 "object_(dropped|slipped|missed)" -- $<TARGET_FILE:graspsim> trial --object block
                     --grip-friction 0 --case ${case} --engine ${engine} --no-report
                     --out ${CMAKE_BINARY_DIR}/artifacts/trial_block_mu0_${engine}_c${case})
  endforeach()
endforeach()
# With no friction anywhere (the table too) Bullet loses it as well (case 2: the fingers push it out
# while closing). ODE in case 1 does not: the first finger pushes the block across the frictionless
# table into the hand, where it ends up wedged between the links (caged; force closure from the link
# contacts alone), so it is not tested. Bullet in case 1, whose fingers keep closing on the
# frictionless block, squeezes it out at the 20 m/s blow-up bound: reported as simulation_failure.
if("bullet" IN_LIST GRASPSIM_BUILT_ENGINES)
  add_test(NAME cli.trial_block_without_friction_fails.bullet
           COMMAND ${EXPECT} 1 "object_(dropped|slipped|missed)" -- $<TARGET_FILE:graspsim> trial --object block --friction 0
                   --case 2 --engine bullet --no-report --out ${CMAKE_BINARY_DIR}/artifacts/trial_block_mu0_bullet)
endif()

# Their result.json files are checked against the results schema (tests/results).
foreach(engine ode bullet)
  foreach(name trial_block_succeeds.${engine}.case1 trial_block_succeeds.${engine}.case2
               trial_block_without_grip_friction_fails.${engine}.case1 trial_block_without_grip_friction_fails.${engine}.case2
               trial_block_without_friction_fails.${engine} trial_tall_object_depth_succeeds.${engine}
               trial_tall_object_blind_no_approach.${engine})
    if(TEST cli.${name})
      set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP cli_trial_results)
    endif()
  endforeach()
endforeach()

# Export and import (docs/export-import.md): the MJCF and URDF writers and the URDF reader from
# the command line; bad input exits 2 naming the file (and line).
set(EXPORTS ${CMAKE_BINARY_DIR}/artifacts/export)
file(MAKE_DIRECTORY ${EXPORTS})
add_test(NAME cli.export_mjcf
         COMMAND ${EXPECT} 0 "wrote .*default.xml \\(MJCF, [0-9]+ bodies, [1-9][0-9]* mesh files beside it, [0-9]+ convex pieces of concave meshes inline\\)" --
                 $<TARGET_FILE:graspsim> export ${GRASPSIM_ASSET_DIR}/scenes/default.xml --mjcf ${EXPORTS}/default.xml)
add_test(NAME cli.export_rejects.unknown_scene
         COMMAND ${EXPECT} 2 "cannot open scene file" -- $<TARGET_FILE:graspsim> export /nonexistent/scene.xml --mjcf ${EXPORTS}/x.xml)
add_test(NAME cli.export_rejects.unwritable_out
         COMMAND ${EXPECT} 2 "/nonexistent/dir/x.xml: cannot write the export" --
                 $<TARGET_FILE:graspsim> export ${GRASPSIM_ASSET_DIR}/robots/sdh.xml --mjcf /nonexistent/dir/x.xml)
add_test(NAME cli.export_rejects.urdf_of_many_trees
         COMMAND ${EXPECT} 2 "a URDF robot is one tree of bodies, but the scene has [0-9]+ bodies on the world" --
                 $<TARGET_FILE:graspsim> export ${GRASPSIM_ASSET_DIR}/scenes/default.xml --urdf ${EXPORTS}/default.urdf)
add_test(NAME cli.export_rejects.no_format
         COMMAND ${EXPECT} 2 "give --mjcf OUT.xml or --urdf OUT.urdf" -- $<TARGET_FILE:graspsim> export ${GRASPSIM_ASSET_DIR}/robots/sdh.xml)
foreach(robot sdh lwa3)
  add_test(NAME cli.import_urdf.${robot}
           COMMAND ${EXPECT} 0 "wrote .*${robot}.xml \\(scene XML of robot '${robot}'" --
                   $<TARGET_FILE:graspsim> import ${GRASPSIM_ASSET_DIR}/robots/urdf/${robot}.urdf --out ${EXPORTS}/${robot}.xml)
endforeach()
set(BAD_URDF ${CMAKE_CURRENT_SOURCE_DIR}/bad_urdf)
function(bad_urdf name line regex)
  add_test(NAME cli.import_rejects.${name}
           COMMAND ${EXPECT} 2 "${name}.urdf:${line}: .*${regex}" --
                   $<TARGET_FILE:graspsim> import ${BAD_URDF}/${name}.urdf --out ${EXPORTS}/${name}.xml)
endfunction()
bad_urdf(missing_parent 4 "joint 'shoulder': parent link 'bsae' is not a link of this robot")
bad_urdf(joint_cycle 3 "joint cycle: a -> b -> a")
bad_urdf(negative_mass 4 "link 'base': mass must be > 0")
bad_urdf(nan_number 5 "attribute 'xyz': 'nan' is not a finite number")
bad_urdf(package_mesh 2 "names a ROS package")
# The same checks when a scene includes the URDF.
add_test(NAME cli.validate_rejects.urdf_include
         COMMAND ${EXPECT} 2 "negative_mass.urdf:4: link 'base': mass must be > 0" --
                 $<TARGET_FILE:graspsim> validate ${BAD}/includes_bad_urdf.xml --allow-path ${BAD_URDF})

# `graspsim sim` records the bench's range, scan and switch sensors at their rates.
add_test(NAME cli.sim_sensors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_sensors.sh $<TARGET_FILE:graspsim>)
