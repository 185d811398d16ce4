# docs/summary.schema.json against the summary.json of real runs of the swarmbox binary. Skipped
# (exit 77) without python3-jsonschema, except under CI=true (.ci/run), where it must run.
add_test(NAME SummaryJsonSchema
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/summary_schema_test.sh $<TARGET_FILE:swarmbox>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SummaryJsonSchema PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
