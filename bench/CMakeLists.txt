# Benchmarks: numbers, never pass/fail (./vv bench runs them and plots the scaling).
foreach(b soil_step contact_step)
  add_executable(bench_${b} ${b}.cpp)
  target_link_libraries(bench_${b} PRIVATE sphcore benchmark::benchmark vv_warnings)
endforeach()
