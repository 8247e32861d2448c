# Case W1 (VV-CASES.md): the six-block wall collapse. The model (wall_model.*) is a library the
# input-uncertainty sample (validation/six_block_uncertainty) runs as well.
add_library(six_block_model STATIC wall_model.cpp)
target_link_libraries(six_block_model PUBLIC sphcore PRIVATE vv_warnings)
target_include_directories(six_block_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

find_package(Gnuplot REQUIRED)
add_executable(case_six_block_collapse six_block_collapse.cpp)
target_link_libraries(case_six_block_collapse PRIVATE six_block_model vv_warnings)
target_compile_definitions(case_six_block_collapse PRIVATE
  SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  VV_GNUPLOT_EXECUTABLE="${GNUPLOT_EXECUTABLE}"
  VV_GNUPLOT_DIR="${PROJECT_SOURCE_DIR}/reports/gnuplot")
# Coarse (0.5 cm) in the quick tier: 58 s on 2 cores (0.1 s geostatic + 0.4 s to rest, 11,301 steps).
vv_add_case(six_block_collapse_coarse COMMAND case_six_block_collapse --level coarse KIND validation TIER quick TIMEOUT 1200)
# The paper's resolution (0.25 cm): the judged run-out. Known deviation (README "Result"): the model
# wall does not collapse, run-out 53.9 cm against ~68 cm; red in the report.
vv_add_case(six_block_collapse COMMAND case_six_block_collapse --level fine KIND validation TIER full TIMEOUT 14400 THREADS 2
            KNOWN_DEVIATIONS "run-out of Block No. 1 (farthest block front) vs experiment")
# 0.125 cm (the paper's scene with every spacing halved), for the three-level GCI of the run-out
# (six_block_uncertainty): about 8x the 0.25 cm cost, ~30 min on both cores.
vv_add_case(six_block_collapse_finest COMMAND case_six_block_collapse --level finest KIND validation TIER full TIMEOUT 14400 THREADS 2)
