# Case W1 (README.md here): the six-block wall collapse. The model (wall_model.*) is a library the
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
# Known deviation at every level (README "Result"): the model wall does not collapse; the run-out
# of Block No. 1 misses ~68 cm, red in the report.
set(wall_deviation "run-out of Block No. 1 (farthest block front) vs experiment"
                   "wall collapses (a block moves > 1.25 cm or turns > 15 deg)")
# Coarse (0.5 cm) in the quick tier, with the scene's surface contact and with the paper's particle
# contact (the model of the paper and of this case's earlier baselines), side by side.
vv_add_case(six_block_collapse_coarse COMMAND case_six_block_collapse --level coarse KIND validation TIER quick TIMEOUT 1200
            KNOWN_DEVIATIONS ${wall_deviation})
vv_add_case(six_block_collapse_coarse_particles COMMAND case_six_block_collapse --level coarse --contact particles
            KIND validation TIER quick TIMEOUT 1200 KNOWN_DEVIATIONS ${wall_deviation})
# The paper's resolution (0.25 cm): the judged run-out. Known deviation (README "Result"): the model
# wall does not collapse, run-out 53.9 cm against ~68 cm; red in the report.
vv_add_case(six_block_collapse COMMAND case_six_block_collapse --level fine KIND validation TIER full TIMEOUT 14400 THREADS 2
            KNOWN_DEVIATIONS ${wall_deviation})
vv_add_case(six_block_collapse_particles COMMAND case_six_block_collapse --level fine --contact particles KIND validation
            TIER full TIMEOUT 14400 THREADS 2 KNOWN_DEVIATIONS ${wall_deviation})
# 0.125 cm (the paper's scene with every spacing halved), for the three-level GCI of the run-out
# (six_block_uncertainty): about 8x the 0.25 cm cost, ~30 min on both cores.
# Known deviation there too (README, the 0.125 cm paragraph after the 0.5 cm table): with the surface contact the
# finest wall is not at rest at the 2.1 s cap (its backfill rings at 49 Hz, Block No. 1 creeps).
vv_add_case(six_block_collapse_finest COMMAND case_six_block_collapse --level finest KIND validation TIER full TIMEOUT 14400 THREADS 2
            KNOWN_DEVIATIONS ${wall_deviation} "reached rest (KE < 1e-4 of peak) before the end time")
vv_add_case(six_block_collapse_finest_particles COMMAND case_six_block_collapse --level finest --contact particles KIND validation
            TIER full TIMEOUT 14400 THREADS 2 KNOWN_DEVIATIONS ${wall_deviation})
