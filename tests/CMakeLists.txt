# The solver's tests, a folder per library (solver/): core, model (the laws), scene,
# engine (the step and its loops), io (the command line and the run's files).
add_executable(edem_tests
  core/test_huge_pages.cpp
  core/test_neighbors.cpp
  model/test_contact.cpp
  model/test_coulomb.cpp
  model/test_critical_step.cpp
  model/test_adhesion.cpp
  model/test_granular.cpp
  model/test_pore_spring.cpp
  model/test_rotational_bond.cpp
  model/test_sphere_bonds.cpp
  scene/test_config_errors.cpp
  scene/test_fuzz_regressions.cpp
  scene/test_perturb.cpp
  scene/test_random_media.cpp
  scene/test_scenes.cpp
  scene/test_scenes_3d.cpp
  scene/test_scene_keys.cpp
  engine/test_advance.cpp
  engine/test_bond_kernel.cpp
  engine/test_contact_lanes.cpp
  engine/test_energy.cpp
  engine/test_extremes.cpp
  engine/test_guards.cpp
  engine/test_laboratory.cpp
  engine/test_loads.cpp
  engine/test_renumber.cpp
  engine/test_rigid_body.cpp
  engine/test_schemes.cpp
  engine/test_spheres.cpp
  io/test_cli.cpp
  io/test_progress.cpp
  io/test_restart.cpp)
target_link_libraries(edem_tests PRIVATE edem_lib GTest::gtest_main)
target_compile_definitions(edem_tests PRIVATE EDEM_BINARY="$<TARGET_FILE:edem>"
                                              EDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              EDEM_CONFIGS="${PROJECT_SOURCE_DIR}/configs"
                                              EDEM_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions")
target_include_directories(edem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The tests run the binary: it is linked before them, but their objects compile without
# waiting for it (add_dependencies would hold every test unit back until edem links).
set_property(TARGET edem_tests APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:edem>)
# Unity units of eight test files: each file parses GoogleTest, Eigen and the engine, and
# instantiates the engine's templates, once a unit (270 s of CPU as 24 units in a release
# build, 114 s as three). The files' helpers share a namespace within a unit, so two files
# may not give them the same name: shared ones live in support.hpp.
set_target_properties(edem_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
include(GoogleTest)
# ctest runs tests side by side, and some run 2 threads each: OpenMP threads that spin
# at a barrier on an oversubscribed machine hold up the one they wait for, so they sleep.
gtest_discover_tests(edem_tests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The workflow's own tests, with Debian's Python (where Snakemake, pandas and
# matplotlib live), from the repository root.
find_program(DEBIAN_PYTHON /usr/bin/python3 NO_DEFAULT_PATH)
find_program(SNAKEMAKE snakemake)
# The Python (scripts, the run reader, tests, tools) against the repository's .flake8.
find_program(FLAKE8 flake8)
if(FLAKE8)
  add_test(NAME lint.flake8 COMMAND ${FLAKE8} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
if(DEBIAN_PYTHON)
  # The folders are libraries whose includes and links run one way (solver/CMakeLists.txt).
  add_test(NAME layout.layers
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layers.py)
  # The scene reference's table of the laws' parameters is the declarations' (edem keys).
  add_test(NAME docs.key_table
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_key_table.py
                   $<TARGET_FILE:edem> ${PROJECT_SOURCE_DIR}/docs/scene-reference.md)
  # The output tables' schema: python/edem/outputs.json and the reference's table of the
  # outputs' columns are `edem outputs`'s.
  add_test(NAME docs.output_tables
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_outputs.py
                   $<TARGET_FILE:edem> ${PROJECT_SOURCE_DIR}/python/edem/outputs.json
                   ${PROJECT_SOURCE_DIR}/docs/scene-reference.md)
  # Nothing the AVX2 unit compiles can stand in for baseline code at link time.
  add_test(NAME simd.avx2_symbols
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/engine/check_avx2_symbols.py
                   $<TARGET_OBJECTS:edem_simd_avx2> $<TARGET_OBJECTS:edem_simd_avx512>)
  # ParaView files read back with a real XML parser (and by pvpython where installed).
  add_test(NAME vtk.read_back
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/vtk/test_vtk_readback.py
                   $<TARGET_FILE:edem> VtkReadBack)
  # ParaView's own reader: a skip (exit 77) where ParaView is absent, not a pass.
  add_test(NAME vtk.paraview
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/vtk/test_vtk_readback.py
                   $<TARGET_FILE:edem> ParaView)
  set_tests_properties(vtk.read_back vtk.paraview PROPERTIES SKIP_RETURN_CODE 77)
  # The figure and sweep helpers (framing, colours, time labels, units, spellings).
  add_test(NAME workflow.figure_helpers
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_figure_helpers.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # tools/rule_times.py: its help, and which log it reads.
  add_test(NAME tools.rule_times
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_rule_times.py)
  # The Python run reader (python/edem/run.py) against a real run.
  add_test(NAME python.run_reader
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_edem_run.py
                   $<TARGET_FILE:edem>)
  # The laboratory's properties (python/edem/lab.py) against exact answers and a real run.
  add_test(NAME python.lab_properties
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_edem_lab.py
                   $<TARGET_FILE:edem>)
  # The rock laboratory's analysis (python/edem/rock.py): envelopes and thresholds, exact.
  add_test(NAME python.rock_properties
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_edem_rock.py
                   $<TARGET_FILE:edem>)
  # edem's contact forces against LAMMPS's, pair by pair and sphere by sphere (a skip,
  # exit 77, without lmp; a failure then with EDEM_REQUIRE_PEERS=1, as CI sets).
  add_test(NAME peers.lammps_forces
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/peers/test_lammps_forces.py
                   $<TARGET_FILE:edem>)
  set_tests_properties(peers.lammps_forces PROPERTIES SKIP_RETURN_CODE 77)
  # A scene of 1e6 elements: loads, validates, runs three steps; prints its peak memory.
  add_test(NAME large.million_elements
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/large/test_million_elements.py
                   $<TARGET_FILE:edem>)
  set_tests_properties(large.million_elements PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
if(DEBIAN_PYTHON AND SNAKEMAKE)
  add_test(NAME workflow.dry_run
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py DryRun
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME workflow.sweep_config
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py SweepConfig
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(workflow.sweep_config PROPERTIES RUN_SERIAL TRUE)
  add_test(NAME workflow.relocatable
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py Relocatable
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME workflow.external_solver
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py ExternalSolver
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(workflow.external_solver PROPERTIES RUN_SERIAL TRUE)
  # The quick workflow through profiles/slurm into a one-node SLURM cluster started on this
  # machine (as root, with Debian's slurm-wlm and munge; .ci/run installs them).
  find_program(SLURMCTLD slurmctld PATHS /usr/sbin)
  find_program(MUNGED munged PATHS /usr/sbin)
  if(SLURMCTLD AND MUNGED)
    add_test(NAME workflow.slurm_cluster
             COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py SlurmCluster
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # Held to the quick study's tables (workflow.quick's results): the same targets, run locally.
    set_tests_properties(workflow.slurm_cluster PROPERTIES RUN_SERIAL TRUE TIMEOUT 900
                         FIXTURES_REQUIRED quick_study)
  else()
    message(STATUS "slurm-wlm or munge not found: workflow.slurm_cluster skipped")
  endif()
  # The tutorial's commands, as written (a sweep through Snakemake among them).
  add_test(NAME docs.tutorial
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_tutorial.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.tutorial PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
  add_test(NAME workflow.cluster_profile
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py ClusterProfile
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME workflow.quick
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py QuickRun
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The quick run rebuilds nothing but reads the binary: run it after the unit tests.
  set_tests_properties(workflow.quick PROPERTIES RUN_SERIAL TRUE TIMEOUT 900
                       FIXTURES_SETUP quick_study)
  # A second quick study gives the same bytes as the first (after workflow.quick).
  add_test(NAME workflow.same_bytes
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py SameBytes
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(workflow.same_bytes PROPERTIES RUN_SERIAL TRUE TIMEOUT 900
                       FIXTURES_REQUIRED quick_study)
else()
  message(WARNING "snakemake or /usr/bin/python3 not found: workflow tests skipped")
endif()
# The study's Python package (python/edem) on every test's path, as the Snakefile puts it
# on every rule's: no test or script puts it on its path itself.
get_directory_property(EDEM_ALL_TESTS TESTS)
if(EDEM_ALL_TESTS)
  set_property(TEST ${EDEM_ALL_TESTS} APPEND PROPERTY ENVIRONMENT
               "PYTHONPATH=${PROJECT_SOURCE_DIR}/python" "MPLBACKEND=Agg")
endif()
