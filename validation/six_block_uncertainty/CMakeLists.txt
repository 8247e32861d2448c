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

set(samples_fixtures six_block_collapse_coarse_results)
math(EXPR last "${kSamples} - 1")
foreach(i RANGE ${last})
  string(LENGTH "${i}" len)
  set(id ${i})
  if(len EQUAL 1)
    set(id 0${i})
  endif()
  vv_add_case(six_block_sample_${id} COMMAND case_six_block_sample --sample ${i} KIND validation TIER full TIMEOUT 3600)
  list(APPEND samples_fixtures six_block_sample_${id}_results)
endforeach()
vv_add_case(six_block_uncertainty COMMAND case_six_block_uncertainty KIND validation TIER full)
# The gather needs every sample and the coarse nominal run; the 0.25 and 0.125 cm runs only order
# it (without them it falls back to fewer levels and says so).
set_tests_properties(six_block_uncertainty.run PROPERTIES FIXTURES_REQUIRED "${samples_fixtures}"
                     DEPENDS "six_block_collapse.run;six_block_collapse_finest.run")
