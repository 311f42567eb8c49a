# Every result the tests produce validates against docs/results.schema.json (Debian's
# python3-jsonschema), and the schema rejects malformed results.
set(VALIDATE /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_results.py)
add_test(NAME results.schema_rejects_malformed COMMAND ${VALIDATE} --expect-invalid ${CMAKE_CURRENT_SOURCE_DIR}/bad)
# The CLI trials of tests/integration write into artifacts/ (fixture cli_trial_results).
add_test(NAME results.schema_cli_trials COMMAND ${VALIDATE} ${CMAKE_BINARY_DIR}/artifacts)
set_tests_properties(results.schema_cli_trials PROPERTIES FIXTURES_REQUIRED cli_trial_results)
