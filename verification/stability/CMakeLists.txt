add_executable(case_stability stability.cpp)
target_link_libraries(case_stability PRIVATE sphcore vv_warnings)
target_compile_definitions(case_stability PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
foreach(which cfl_sweep long_rest resume)
  vv_add_case(stability_${which} COMMAND case_stability --which ${which} KIND stability TIER quick)
endforeach()
# Runs the same scene on one and on two threads: it needs both cores.
vv_add_case(stability_reproducibility COMMAND case_stability --which reproducibility KIND stability TIER quick THREADS 2)

add_executable(case_fuzz_scenes fuzz_scenes.cpp)
target_link_libraries(case_fuzz_scenes PRIVATE sphcore vv_warnings)
target_compile_definitions(case_fuzz_scenes PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vv_add_case(stability_fuzz_scenes COMMAND case_fuzz_scenes --inputs 300 --seconds 60 KIND stability TIER quick)
vv_add_case(stability_fuzz_scenes_full COMMAND case_fuzz_scenes --inputs 1e9 --seconds 300 KIND stability TIER full)
