# Benchmarks: numbers, never pass/fail (./vv bench runs them and plots the scaling).
foreach(b soil_step contact_step)
  add_executable(bench_${b} ${b}.cpp)
  target_link_libraries(bench_${b} PRIVATE sphcore benchmark::benchmark vv_warnings)
endforeach()
# Time to solution: whole runs, one per process (time_to_solution.sh; ./vv bench --time-to-solution).
add_executable(bench_time_to_solution time_to_solution.cpp)
target_link_libraries(bench_time_to_solution PRIVATE six_block_model vv_warnings)
target_compile_definitions(bench_time_to_solution PRIVATE BENCH_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
                           SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
