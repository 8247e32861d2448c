add_executable(case_six_block_height six_block_height.cpp)
target_link_libraries(case_six_block_height PRIVATE six_block_model vv_warnings)
target_compile_definitions(case_six_block_height PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Full tier: five coarse runs (4-8 courses) and three at the paper's 0.25 cm (5-7 courses).
# Known deviation (README): the model's critical height is not the experiment's 6 courses.
vv_add_case(six_block_height COMMAND case_six_block_height --level coarse KIND validation TIER full TIMEOUT 7200
            KNOWN_DEVIATIONS "critical number of courses (smallest that collapses, 0 if none up to the largest run)")
vv_add_case(six_block_height_fine COMMAND case_six_block_height --level fine KIND validation TIER full TIMEOUT 14400
            THREADS 2 KNOWN_DEVIATIONS "critical number of courses (smallest that collapses, 0 if none up to the largest run)")
