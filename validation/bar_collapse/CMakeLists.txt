add_executable(case_bar_collapse bar_collapse.cpp)
target_link_libraries(case_bar_collapse PRIVATE sphcore GSL::gsl vv_warnings)
target_compile_definitions(case_bar_collapse PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Quick: 4 and 2 mm (1250 and 5000 particles, ~1 min on one core), judged at 2 mm. Full: 4, 2 and
# 1 mm (20,000 particles, ~26 min on one shared core) and the three-grid GCI, judged at 1 mm.
# Known deviations (README "Result"): the failure line is 7 deg flatter than the experiment's at
# every level, grid-converged (GCI 1.2 %): a model error, not a numerical one. (The toe at 1 mm,
# +6 % before the fixed base held a load statically, is +0.2 % since: README.)
vv_add_case(bar_collapse COMMAND case_bar_collapse KIND validation TIER quick TIMEOUT 600
            KNOWN_DEVIATIONS "failure-line angle (displacement > 2 mm) (2 mm)")
vv_add_case(bar_collapse_full COMMAND case_bar_collapse KIND validation TIER full TIMEOUT 14400 THREADS 2
            KNOWN_DEVIATIONS "failure-line angle (displacement > 2 mm) (1 mm)")
