# Input uncertainty of the six-block wall: one CTest case per Latin-hypercube
# point of the coarse model (so `ctest -j` spreads them) and a gather case with the sensitivities
# and the ASME V&V 20 comparison. Each point costs one coarse run (about 1 minute on 2 cores).
add_library(six_block_design STATIC design.cpp)
target_link_libraries(six_block_design PUBLIC six_block_model GSL::gsl PRIVATE vv_warnings)
target_include_directories(six_block_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set(kSamples 10)  # Latin-hypercube points; > 6 inputs + 1 so the regression keeps a residual
target_compile_definitions(six_block_design PUBLIC SIX_BLOCK_SAMPLES=${kSamples})

add_executable(case_six_block_sample sample.cpp)
target_link_libraries(case_six_block_sample PRIVATE six_block_design vv_warnings)
target_compile_definitions(case_six_block_sample PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_executable(case_six_block_uncertainty gather.cpp)
target_link_libraries(case_six_block_uncertainty PRIVATE six_block_design vv_warnings)

# One study per contact model: the scene's surface contact (cases six_block_sample_NN,
# six_block_uncertainty) and the paper's particle contact (six_block_sample_particles_NN,
# six_block_uncertainty_particles), each gathered with the run-outs of its own model's levels.
math(EXPR last "${kSamples} - 1")
# Known deviation (README "Result"): with the surface contact three points of the default design,
# the walls at or just past their limit state, still move at the 6 s cap; their run-outs are lower
# bounds. The particle contact's rows (6-8 % more friction felt) stop all ten.
set(moving_at_cap_surface 01 06 08)
foreach(model surface particles)
  if(model STREQUAL "surface")
    set(suffix "")
  else()
    set(suffix "_${model}")
  endif()
  set(samples_fixtures six_block_collapse_coarse${suffix}_results)
  foreach(i RANGE ${last})
    string(LENGTH "${i}" len)
    set(id ${i})
    if(len EQUAL 1)
      set(id 0${i})
    endif()
    set(deviation "")
    if(model STREQUAL "surface" AND id IN_LIST moving_at_cap_surface AND kSamples EQUAL 10)
      set(deviation KNOWN_DEVIATIONS "reached rest before the end time")
    endif()
    vv_add_case(six_block_sample${suffix}_${id} COMMAND case_six_block_sample --sample ${i} --contact ${model}
                KIND validation TIER full TIMEOUT 3600 ${deviation})
    list(APPEND samples_fixtures six_block_sample${suffix}_${id}_results)
  endforeach()
  vv_add_case(six_block_uncertainty${suffix} COMMAND case_six_block_uncertainty --contact ${model} KIND validation TIER full)
  # The gather needs every sample and the coarse nominal run; the 0.25 and 0.125 cm runs and the
  # time-step study only order it (without them it falls back to fewer levels, or to the spatial
  # part of u_num, and says so).
  set_tests_properties(six_block_uncertainty${suffix}.run PROPERTIES FIXTURES_REQUIRED "${samples_fixtures}"
                       DEPENDS "six_block_collapse${suffix}.run;six_block_collapse_finest${suffix}.run;time_step_study.run")
endforeach()

# The sample program's command line: --help gives the usage, a --sample that is not a point of
# the design (of the default size, or of --points N) and a --points that is not a size errors naming
# the allowed range, all without running a wall.
add_test(NAME cli.six_block_sample_usage COMMAND sh -c "$<TARGET_FILE:case_six_block_sample> --help | grep -q 'usage:' && \
  { $<TARGET_FILE:case_six_block_sample> --case x --results . --sample x 2> err_sample.txt; rc=$?; cat err_sample.txt; test $rc -eq 2; } && \
  grep -qF -- '--sample' err_sample.txt && grep -qF 'an integer in [0, ${kSamples})' err_sample.txt && \
  { $<TARGET_FILE:case_six_block_sample> --case x --results . --points 5 --sample 7 2> err_points.txt; rc=$?; cat err_points.txt; test $rc -eq 2; } && \
  grep -qF 'an integer in [0, 5)' err_points.txt && \
  { $<TARGET_FILE:case_six_block_sample> --case x --results . --points 0 --sample 0 2> err_points0.txt; rc=$?; cat err_points0.txt; test $rc -eq 2; } && \
  grep -qF -- \"--points '0': an integer in [1, 10000]\" err_points0.txt && \
  { $<TARGET_FILE:case_six_block_uncertainty> --case x --results . --points 2.5 2> err_gather.txt; rc=$?; cat err_gather.txt; test $rc -eq 2; } && \
  grep -qF -- \"--points '2.5'\" err_gather.txt")
set_tests_properties(cli.six_block_sample_usage PROPERTIES LABELS "unit;quick")

# The design's defining property (each of the N strata of every input holds one point), quick.
vv_add_unit(six_block_design_test design_test.cpp)
target_link_libraries(six_block_design_test PRIVATE six_block_design)
