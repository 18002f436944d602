include(GoogleTest)
# One test executable per area, so that each area builds on its own.
set(area_libs_sph floatsph_sph)
set(area_libs_io floatsph_sph)
set(area_libs_configs floatsph_configs)
set(area_libs_bodies floatsph_bodies)
set(area_libs_coupling floatsph_coupling)
set(area_libs_integration floatsph_coupling)
set(area_libs_waves floatsph_waves)
foreach(area sph io configs bodies coupling integration waves)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(sources)
    add_executable(test_${area} ${sources})
    target_link_libraries(test_${area} PRIVATE ${area_libs_${area}} nlohmann_json::nlohmann_json
                          GTest::gtest_main)
    target_compile_definitions(test_${area} PRIVATE
      FLOATSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      FLOATSPH_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/tests/reference")
    if(area STREQUAL "integration" OR area STREQUAL "coupling")
      add_dependencies(test_${area} floatsph)
      target_compile_definitions(test_${area} PRIVATE FLOATSPH_BINARY="$<TARGET_FILE:floatsph>")
    endif()
    # ctest runs two tests at once on 2 cores: one OpenMP thread each, since
    # oversubscribed OpenMP barriers cost a scheduler slice per parallel region.
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endforeach()

# The validation tools' own numerics (Python, numpy from Debian).
find_program(FLOATSPH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FLOATSPH_PYTHON3)
  add_test(NAME PotentialFlow.AddedMass
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_potential_flow.py)
  add_test(NAME SlammingTheory.Wedge
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_slamming_theory.py)
  foreach(part SemicircleDeepWater Consistency RectangleFiniteDepth Response CommandLine)
    add_test(NAME RadiationBEM.${part}
             COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_radiation_bem.py ${part})
    # numpy's BLAS on one thread, as two tests run at once on 2 cores
    set_tests_properties(RadiationBEM.${part} PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1;OMP_NUM_THREADS=1")
  endforeach()
  add_test(NAME WaveAnalysis.Records
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_wave_analysis.py)
  # tools/wave_grid.py: the kh x H/L grid's flumes and its analysis, on made-up records.
  add_test(NAME WaveGrid.FlumesAndAnalysis
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_wave_grid.py)
  # tools/radiation_sph.py: the fit on synthetic records, a coarse forced-heave
  # SPH run (configs/radiation_box_2d.yaml, dp 0.025) and the half-immersed circle
  # (configs/radiation_circle_2d.yaml, dp 0.0125) against the BEM's a33 and b33.
  add_test(NAME RadiationSPH.Fit
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_radiation_sph.py Fit)
  add_test(NAME RadiationSPH.ForcedHeaveCoarse
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_radiation_sph.py
                   ForcedHeaveCoarse)
  add_test(NAME RadiationSPH.ForcedHeaveCircle
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_radiation_sph.py
                   ForcedHeaveCircle)
  # tools/response_sph.py on a synthetic run (a one-step run's scene, known
  # records), and the box in waves (configs/wave_response_box_2d.yaml, dp
  # 0.025, T = 1.5 s) with its empty flume against linear theory.
  add_test(NAME ResponseSPH.KnownMotions
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_response_sph.py
                   ResponseAnalysis)
  add_test(NAME ResponseSPH.InWavesCoarse
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_response_sph.py
                   InWavesCoarse)
  set_tests_properties(RadiationSPH.Fit RadiationSPH.ForcedHeaveCoarse RadiationSPH.ForcedHeaveCircle ResponseSPH.KnownMotions ResponseSPH.InWavesCoarse PROPERTIES ENVIRONMENT
                       "FLOATSPH_BINARY=$<TARGET_FILE:floatsph>;OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  # The cylinder-entry scores (same points as delta+-SPH's, the free-fall
  # bound, the difference from delta+-SPH's curve) on made-up trajectories.
  add_test(NAME ValidationReport.EntryMetrics
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_entry_metrics.py)
  add_test(NAME ValidationReport.NoAbsolutePaths
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_report_paths.py)
  # tools/fuzz.py: random valid scenes finish or exit 1 with a message and
  # leave whole files; broken variants of configs/*.yaml exit 0 or 2 naming a line.
  add_test(NAME Fuzz.ScenesQuick
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/fuzz.py scenes --quick
                   --timeout 120 --floatsph $<TARGET_FILE:floatsph>)
  add_test(NAME Fuzz.BrokenYamlQuick
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/fuzz.py yaml --quick
                   --floatsph $<TARGET_FILE:floatsph>)
  set_tests_properties(Fuzz.ScenesQuick Fuzz.BrokenYamlQuick PROPERTIES TIMEOUT 600)
  # tools/stress.py: the stress suite's figures and verdicts on hand-made
  # outputs, and its quick rows run: every one must pass, but for the known
  # defects that tools/stress.py lists (KNOWN_QUICK_DEFECTS), which must still
  # fail the way they are listed (issue #11).
  add_test(NAME Stress.Metrics
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_stress.py)
  add_test(NAME Stress.Quick
           COMMAND ${FLOATSPH_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/stress.py --quick
                   --floatsph $<TARGET_FILE:floatsph>)
  set_tests_properties(Stress.Quick PROPERTIES TIMEOUT 600)
endif()
