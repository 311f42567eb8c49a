# The layering rules (docs/ARCHITECTURE.md) hold for every include of the source tree, and the
# checker finds each kind of violation in its fixture tree (so the first test can fail).
set(CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py)
add_test(NAME layering.source_tree COMMAND ${CHECK} ${PROJECT_SOURCE_DIR})
add_test(NAME layering.detects_violations COMMAND ${CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
set_tests_properties(layering.detects_violations PROPERTIES
                     PASS_REGULAR_EXPRESSION "6 violations")
