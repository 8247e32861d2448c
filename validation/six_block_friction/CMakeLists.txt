add_executable(case_six_block_friction six_block_friction.cpp)
target_link_libraries(case_six_block_friction PRIVATE six_block_model vv_warnings)
target_compile_definitions(case_six_block_friction PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# A study beyond the paper (README): every metric is information; the review table marks the
# kinetic ratios that reproduce both of the experiment's observations. Full tier: 12 coarse runs
# (~25 min on one core), 12 coarse with a 1 mm/s stick window, and 12 at the paper's 0.25 cm.
vv_add_case(six_block_friction COMMAND case_six_block_friction --level coarse KIND validation TIER full TIMEOUT 7200)
# The same coarse study with Karnopp's window at 1 mm/s instead of the scenes' 1 cm/s (README: the
# wall's creep is slower than the default window, so there its ratio never acts).
vv_add_case(six_block_friction_window COMMAND case_six_block_friction --level coarse --stick-speed 0.001 KIND validation
            TIER full TIMEOUT 7200)
vv_add_case(six_block_friction_fine COMMAND case_six_block_friction --level fine KIND validation TIER full TIMEOUT 21600
            THREADS 2)
