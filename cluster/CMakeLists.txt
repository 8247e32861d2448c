# The cluster path (README.md here): vv_slurm turns CTest's own test list into Slurm jobs.
add_executable(vv_slurm vv_slurm.cpp)
target_link_libraries(vv_slurm PRIVATE nlohmann_json::nlohmann_json vv_warnings)

# The plan vv_slurm derives from a fabricated CTest list (tests/ctest_list.json), without a scheduler:
# a family NAME_NN becomes one array, each run before its check, the gather after the whole family
# and the report after every run; PROCESSORS gives the cpus, TIMEOUT the limit (+1 min); --points
# rebuilds the family with N elements; bad options name the option and the allowed values.
add_test(NAME cli.vv_slurm_plan COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/plan_test.sh $<TARGET_FILE:vv_slurm>
         ${CMAKE_CURRENT_SOURCE_DIR}/tests/ctest_list.json)
set_tests_properties(cli.vv_slurm_plan PROPERTIES LABELS "unit;quick")

# A real scheduler: a private single-node Slurm on this machine runs the quick tier's cases through
# ./vv report --slurm, and the results must be those of a local run (the audit, 0 beyond tolerance).
# It reruns the quick tier (~500-600 s on 2 cores), so it is in neither tier: label slurm, run by hand
# (ctest -L slurm) and by ./vv report (every test). Skipped (77) where Slurm cannot run.
add_test(NAME slurm.quick_tier COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(slurm.quick_tier PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77 TIMEOUT 5400 RUN_SERIAL TRUE)
