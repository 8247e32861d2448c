# Case W1-LE: the limit-equilibrium reference of the six-block wall (README.md here). Analytic, a
# fraction of a second: quick tier. The input ranges come from the uncertainty study's design.
add_executable(case_six_block_limit_equilibrium six_block_limit_equilibrium.cpp)
target_link_libraries(case_six_block_limit_equilibrium PRIVATE sphcore six_block_design vv_warnings)
target_compile_definitions(case_six_block_limit_equilibrium PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Known deviations (README "Verdict"): with the paper's inputs no idealisation puts the critical
# number of courses at the experiment's 6 (7, none up to 60, 10, 9); red in the report.
vv_add_case(six_block_limit_equilibrium COMMAND case_six_block_limit_equilibrium KIND validation TIER quick TIMEOUT 120
            KNOWN_DEVIATIONS "critical courses, battered_back, paper inputs" "critical courses, vertical_back_phi, paper inputs"
                             "critical courses, stepped_face, paper inputs" "critical courses, rankine_back, paper inputs")
