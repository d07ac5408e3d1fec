cmake_minimum_required(VERSION 3.25)
project(rheodem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RHEO_BUILD_TESTS "Build the test suite" ON)
option(RHEO_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(RHEO_WERROR "Treat warnings as errors" OFF)
option(RHEO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RHEO_FUZZ "Build the libFuzzer targets fuzz/fuzz_*.cpp (clang only; preset fuzz)" OFF)

# Deterministic floating point: no FMA contraction (it is the one value-changing transform
# compilers enable by default), no fast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC notes that 32- and 64-byte vector arguments change the ABI without AVX / AVX-512; rheodem
# passes them only between inline functions of one translation unit (src/core/simd.h), so the note
# never applies.
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
if(RHEO_WERROR)
  add_compile_options(-Werror)
endif()
if(RHEO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RHEO_FUZZ)
  # Everything instrumented for coverage and checked by ASan + UBSan; only the fuzzers link the
  # libFuzzer driver (docs/reliability.md).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG)  # header-only: Boost.Math, Boost.Random (stats/)
find_package(NLopt REQUIRED)  # BOBYQA for the Gaussian-process hyperparameters (stats/gaussian_process.cpp)

# Version and git revision for manifest.json: written at configure time and again at every build
# (cmake/git_version.cmake), so the binary names the commit it was built from.
set(RHEO_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/rheo_version.h
                      -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${RHEO_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake)
add_custom_target(rheo_version
                  COMMAND ${CMAKE_COMMAND} ${RHEO_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/rheo_version.h
                  COMMENT "git revision for rheo_version.h" VERBATIM)

# The layers: one library per directory of src/, declared in layer order; each links only layers
# declared above it, and a build-time check fails the build on an include of a layer a file may
# not see (cmake/layers.cmake; the graph is drawn in docs/architecture.md). Third-party libraries
# are linked where they are used: PUBLIC where a layer's headers include them.
include(cmake/layers.cmake)
rheo_layer(core)
rheo_layer(particles PUBLIC core)
target_link_libraries(rheo_particles PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
rheo_layer(contact PUBLIC core)  # contact/models.cpp: the runtime view of the model table
rheo_layer(mesh PUBLIC core)
rheo_layer(config PUBLIC contact core particles)
target_link_libraries(rheo_config PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                                  PRIVATE fmt::fmt)
rheo_layer(model PUBLIC config contact core mesh particles)
target_link_libraries(rheo_model PRIVATE fmt::fmt)
# OpenMP from state/ up: the team code (state/team_rows.h) and every stage that runs in it.
rheo_layer(state PUBLIC core mesh model)
target_link_libraries(rheo_state PUBLIC OpenMP::OpenMP_CXX)
rheo_layer(collide PUBLIC model state)
target_link_libraries(rheo_collide PRIVATE fmt::fmt)
rheo_layer(dynamics PUBLIC model state PRIVATE contact core mesh)
target_link_libraries(rheo_dynamics PUBLIC fmt::fmt)  # dynamics/mesh_batch.h
rheo_layer(step PUBLIC model state PRIVATE collide dynamics)
target_link_libraries(rheo_step PRIVATE fmt::fmt)
rheo_layer(measure PUBLIC core model state)
rheo_layer(io PUBLIC config core measure model state)
target_link_libraries(rheo_io PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
rheo_layer(ft4 PUBLIC config core io model state PRIVATE dynamics measure particles step)
target_link_libraries(rheo_ft4 PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
rheo_layer(run PUBLIC config core io model state
               PRIVATE contact dynamics ft4 measure mesh particles step)
target_link_libraries(rheo_run PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
rheo_layer(stats PRIVATE core)
target_link_libraries(rheo_stats PUBLIC Eigen3::Eigen PRIVATE fmt::fmt Boost::headers NLopt::nlopt)
rheo_layer(study PUBLIC io stats PRIVATE config core run)
target_link_libraries(rheo_study PUBLIC nlohmann_json::nlohmann_json
                                 PRIVATE tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen)
# Calibration (docs/calibration.md): surrogates, MCMC and the sequential loop over the study runner.
rheo_layer(calibrate PUBLIC io stats study PRIVATE config core)
target_link_libraries(rheo_calibrate PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                     PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
rheo_layer(app PRIVATE calibrate core mesh run study EXCLUDE main.cpp)
target_link_libraries(rheo_app PRIVATE CLI11::CLI11 fmt::fmt)
target_compile_definitions(rheo_app PRIVATE RHEO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The Python package's C++ side, beside app/ (python_api.cpp; module.cpp is the pybind11 module,
# built below when pybind11 and Python 3 are found).
rheo_layer(python PUBLIC run PRIVATE config core study EXCLUDE module.cpp)
rheo_layers_cover_src()
# The git revision (rheo_version.h) for the manifest, the checkpoint and --version.
foreach(layer io run)
  target_include_directories(rheo_${layer} PRIVATE ${CMAKE_BINARY_DIR}/generated)
  add_dependencies(rheo_${layer} rheo_version)
endforeach()

# rheo_link_included_layers(TARGET FILE...): links TARGET to the layer of every `#include "X/..."`
# of the files and of the tests/support headers they include, and to the third-party libraries
# they include directly (tests, benchmarks and fuzzers link what they include; a test that
# includes a tests/support header with a .cpp links rheo_test_support_code). The files are
# configure dependencies, so a new include relinks.
set(RHEO_THIRD_PARTY_INCLUDES fmt fmt::fmt nlohmann nlohmann_json::nlohmann_json
                              toml++ tomlplusplus::tomlplusplus Eigen Eigen3::Eigen)
function(rheo_link_included_layers target)
  get_property(declared GLOBAL PROPERTY RHEO_LAYERS)
  set(todo ${ARGN})
  set(done "")
  set(libs "")
  while(todo)
    list(POP_FRONT todo f)
    if(f IN_LIST done)
      continue()
    endif()
    list(APPEND done ${f})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
    file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<][A-Za-z0-9_+]+/")
    foreach(line IN LISTS includes)
      if(line MATCHES "<([A-Za-z0-9_+]+)/")
        list(FIND RHEO_THIRD_PARTY_INCLUDES ${CMAKE_MATCH_1} at)
        if(at GREATER_EQUAL 0)
          math(EXPR at "${at} + 1")
          list(GET RHEO_THIRD_PARTY_INCLUDES ${at} lib)
          list(APPEND libs ${lib})
        endif()
        continue()
      endif()
      string(REGEX MATCH "\"([A-Za-z0-9_]+)/([^\"]*)\"" m "${line}")
      if(CMAKE_MATCH_1 IN_LIST declared)
        list(APPEND libs rheo_${CMAKE_MATCH_1})
      elseif(CMAKE_MATCH_1 STREQUAL "support" AND EXISTS ${CMAKE_SOURCE_DIR}/tests/support/${CMAKE_MATCH_2})
        list(APPEND todo ${CMAKE_SOURCE_DIR}/tests/support/${CMAKE_MATCH_2})
        string(REGEX REPLACE "\\.h$" ".cpp" twin ${CMAKE_SOURCE_DIR}/tests/support/${CMAKE_MATCH_2})
        if(EXISTS ${twin} AND NOT target STREQUAL "rheo_test_support_code")
          list(APPEND libs rheo_test_support_code)
        endif()
      endif()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES libs)
  target_link_libraries(${target} PRIVATE ${libs})
endfunction()

# Optional MPI: `mpirun -np N rheodem study ...` hands cases out across ranks (src/study/
# mpi_dispatch.cpp). Without MPI the study runner still has --jobs and --shard I/N.
option(RHEO_WITH_MPI "Build the MPI study dispatcher when MPI is found" ON)
if(RHEO_WITH_MPI)
  include(CheckLanguage)
  check_language(C)  # FindMPI's C component needs the C language
  if(CMAKE_C_COMPILER)
    enable_language(C)
    find_package(MPI COMPONENTS C QUIET)
  endif()
endif()
if(MPI_C_FOUND)
  target_link_libraries(rheo_study PRIVATE MPI::MPI_C)
  target_compile_definitions(rheo_study PRIVATE RHEO_HAVE_MPI=1)
  find_program(RHEO_MPIEXEC NAMES mpirun mpiexec)
  message(STATUS "rheodem: MPI study dispatcher enabled (${RHEO_MPIEXEC})")
else()
  message(STATUS "rheodem: MPI not found; studies use --jobs and --shard only")
endif()

add_executable(rheodem ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
target_link_libraries(rheodem PRIVATE rheo_app rheo_core CLI11::CLI11)
target_include_directories(rheodem PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(rheodem rheo_version)
install(TARGETS rheodem RUNTIME DESTINATION bin)
# The scripts that `rheodem report` (app/cmd_report.cpp: <exe>/../share/rheodem/report.py when the
# source tree is gone) and docs/paraview.md use, beside the installed executable.
install(FILES scripts/report.py scripts/paraview_state.py scripts/paraview_snapshot.py DESTINATION share/rheodem)
install(FILES LICENSE README.md DESTINATION share/doc/rheodem)

# The Python package rheodem (docs/python.md): the extension module rheodem._rheodem (pybind11,
# src/python/) and the pure-Python files of python/rheodem/, both in BUILD/python/rheodem/, so
# that `PYTHONPATH=BUILD/python /usr/bin/python3 -c "import rheodem"` works after the build; the
# install rule puts them in RHEO_PYTHON_INSTALL_DIR. Not in sanitizer or fuzzer builds (an
# instrumented module does not load into an uninstrumented interpreter).
option(RHEO_BUILD_PYTHON "Build the Python package rheodem when pybind11 and Python 3 are found" ON)
set(RHEO_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the Python package rheodem (relative to the prefix)")
set(RHEO_PYTHON_BUILT OFF)
if(RHEO_BUILD_PYTHON AND (RHEO_SANITIZE OR RHEO_FUZZ))
  message(STATUS "rheodem: Python package not built in a sanitizer or fuzzer build")
elseif(RHEO_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy, pandas and matplotlib
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(RHEO_PYTHON_BUILT ON)
    # The module is a shared object: the layers it links are compiled position-independent
    # (without semantic interposition, so that GCC inlines within a file as it does without -fPIC).
    get_property(rheo_all_layers GLOBAL PROPERTY RHEO_LAYERS)
    foreach(layer IN LISTS rheo_all_layers)
      get_target_property(layer_type rheo_${layer} TYPE)
      if(NOT layer_type STREQUAL "INTERFACE_LIBRARY")
        set_target_properties(rheo_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
        target_compile_options(rheo_${layer} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
      endif()
    endforeach()
    pybind11_add_module(rheo_python_module MODULE NO_EXTRAS ${CMAKE_SOURCE_DIR}/src/python/module.cpp)
    target_link_libraries(rheo_python_module PRIVATE rheo_python)
    target_compile_definitions(rheo_python_module PRIVATE RHEODEM_EXE="$<TARGET_FILE:rheodem>")
    set_target_properties(rheo_python_module PROPERTIES OUTPUT_NAME _rheodem
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/rheodem)
    add_dependencies(rheo_python_module rheodem)  # studies run their cases with the executable
    file(GLOB RHEO_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/rheodem/*.py)
    set(rheo_python_copies "")
    foreach(f IN LISTS RHEO_PYTHON_FILES)
      get_filename_component(fname ${f} NAME)
      set(out ${CMAKE_BINARY_DIR}/python/rheodem/${fname})
      add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${out} DEPENDS ${f} VERBATIM)
      list(APPEND rheo_python_copies ${out})
    endforeach()
    add_custom_target(rheo_python_files ALL DEPENDS ${rheo_python_copies}
                      COMMENT "Python package rheodem in ${CMAKE_BINARY_DIR}/python")
    add_dependencies(rheo_python_module rheo_python_files)
    install(TARGETS rheo_python_module LIBRARY DESTINATION ${RHEO_PYTHON_INSTALL_DIR}/rheodem)
    install(FILES ${RHEO_PYTHON_FILES} DESTINATION ${RHEO_PYTHON_INSTALL_DIR}/rheodem)
    message(STATUS "rheodem: Python package in ${CMAKE_BINARY_DIR}/python (PYTHONPATH=${CMAKE_BINARY_DIR}/python "
                   "${Python3_EXECUTABLE}; docs/python.md)")
  else()
    message(STATUS "rheodem: Python package NOT built: needs pybind11 (Debian pybind11-dev) and Python 3 with "
                   "its headers (python3-dev); scripts/install-deps.sh installs both")
  endif()
endif()

if(RHEO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One executable per tests/test_*.cpp, linking the layers it includes; tests/support/*.cpp is
  # shared scenario code (rheo_test_support_code), tests/support/*.h shared helpers.
  add_library(rheo_test_support INTERFACE)
  target_include_directories(rheo_test_support INTERFACE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(rheo_test_support INTERFACE GTest::gtest)
  file(GLOB RHEO_TEST_SUPPORT_CODE CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/support/*.cpp)
  # The test programs' own code (not the layers they test, which keep the build type's flags) is
  # compiled at RHEO_TEST_OPT: -O1 in Release (at -O3 it is half of a clean build's compile time,
  # ninja log, and runs for seconds), -O0 in the ASan preset (its -O1 build is the longest step
  # of .ci/run), the build type's own flags otherwise. Without fast-math and with
  # -ffp-contract=off the optimisation level changes no result.
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    set(rheo_test_opt_default -O1)
  else()
    set(rheo_test_opt_default "")
  endif()
  set(RHEO_TEST_OPT "${rheo_test_opt_default}" CACHE STRING "Optimisation flags for the test programs' own code")
  add_library(rheo_test_support_code STATIC ${RHEO_TEST_SUPPORT_CODE})
  target_compile_options(rheo_test_support_code PRIVATE ${RHEO_TEST_OPT})
  target_link_libraries(rheo_test_support_code PUBLIC rheo_test_support)
  rheo_link_included_layers(rheo_test_support_code ${RHEO_TEST_SUPPORT_CODE})
  file(GLOB RHEO_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.cpp)
  set(RHEO_LONG_TESTS test_ft4_module_physics test_calibrate_cli test_calibrate_cluster test_ft4_program test_ft4_modules test_resume test_ft4_clumps test_mesh_engine test_paper_studies
                      test_study_runner test_study_categorical test_study_adopt test_band_energy test_tables
                      test_report test_vtk_output)
  foreach(test_src ${RHEO_TESTS})
    get_filename_component(test_name ${test_src} NAME_WE)
    add_executable(${test_name} ${test_src})
    target_link_libraries(${test_name} PRIVATE rheo_test_support GTest::gtest_main)
    target_compile_options(${test_name} PRIVATE ${RHEO_TEST_OPT})
    rheo_link_included_layers(${test_name} ${test_src})
    # (rheodem, a dependency, generates rheo_version.h first)
    target_include_directories(${test_name} PRIVATE ${CMAKE_BINARY_DIR}/generated)
    target_compile_definitions(${test_name} PRIVATE RHEODEM_EXE="$<TARGET_FILE:rheodem>"
                                                    RHEO_MPIEXEC="${RHEO_MPIEXEC}"
                                                    RHEO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_dependencies(${test_name} rheodem)
    # A clean build has no ctest cost data: the executables of whole runs (tens of seconds each)
    # get a cost, so that `ctest -j` starts them first instead of leaving them for the end.
    set(test_cost 1)
    if(test_name IN_LIST RHEO_LONG_TESTS)
      set(test_cost 100)
    endif()
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 900 COST ${test_cost} ENVIRONMENT "OMP_WAIT_POLICY=passive")
  endforeach()

  # The Python package's tests (tests/python/, docs/python.md), with the interpreter it was built for.
  if(RHEO_PYTHON_BUILT)
    foreach(py_test Case Run Interrupt Readers Study FiveLines Calibrate)
      add_test(NAME Python.${py_test}
               COMMAND ${Python3_EXECUTABLE} -m unittest -v test_rheodem.${py_test}Test
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/python)
      set_tests_properties(Python.${py_test} PROPERTIES TIMEOUT 120
                           ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;RHEO_TEST_TMP=${CMAKE_BINARY_DIR}/python-tests;OMP_WAIT_POLICY=passive")
    endforeach()
  endif()

  # bench/compare_liggghts.py on a tiny bed without LIGGGHTS (docs/performance.md).
  add_test(NAME Bench.WholeTestCompareScript
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/check_bench_compare.py $<TARGET_FILE:rheodem>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bench-compare-test)
  set_tests_properties(Bench.WholeTestCompareScript PROPERTIES TIMEOUT 120 ENVIRONMENT "OMP_WAIT_POLICY=passive")

  # Real ParaView, where it is installed (Debian's paraview and python3-paraview with xvfb; not
  # a dependency and not in CI): a small program run opened with scripts/paraview_snapshot.py.
  find_program(RHEO_PVBATCH pvbatch)
  find_program(RHEO_XVFB_RUN xvfb-run)
  if(RHEO_PVBATCH AND RHEO_XVFB_RUN)
    add_test(NAME ParaView.SnapshotOfAProgramRun
             COMMAND ${CMAKE_SOURCE_DIR}/tests/paraview_snapshot_test.sh $<TARGET_FILE:rheodem>
                     ${CMAKE_SOURCE_DIR} ${RHEO_PVBATCH} ${RHEO_XVFB_RUN})
    set_tests_properties(ParaView.SnapshotOfAProgramRun PROPERTIES TIMEOUT 300)
  endif()

  # The layer check itself: a fixture project of three layers, built once clean and once with
  # each kind of violation; the build must fail on exactly that include (tests/layers/).
  foreach(variant none upward header_private unlinked)
    add_test(NAME Layers.Fixture_${variant}
             COMMAND ${CMAKE_COMMAND} -DVARIANT=${variant} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_BINARY_DIR}/layers-fixture/${variant}
                     -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
                     -P ${CMAKE_SOURCE_DIR}/tests/layers/expect_build.cmake)
    set_tests_properties(Layers.Fixture_${variant} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

if(RHEO_FUZZ)
  file(GLOB RHEO_FUZZERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz/fuzz_*.cpp)
  foreach(fuzz_src ${RHEO_FUZZERS})
    get_filename_component(fuzz_name ${fuzz_src} NAME_WE)
    add_executable(${fuzz_name} ${fuzz_src})
    rheo_link_included_layers(${fuzz_name} ${fuzz_src} ${CMAKE_SOURCE_DIR}/fuzz/fuzz_input_file.h)
    target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The rheodem side of the LIGGGHTS single-sphere mesh scenes (bench/liggghts/scenes/run.sh).
add_executable(rheo_scene_probe bench/liggghts/scenes/scene_probe.cpp)
rheo_link_included_layers(rheo_scene_probe ${CMAKE_SOURCE_DIR}/bench/liggghts/scenes/scene_probe.cpp)

if(RHEO_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB RHEO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
    if(RHEO_BENCH_SOURCES)
      add_executable(rheo_bench ${RHEO_BENCH_SOURCES})
      target_link_libraries(rheo_bench PRIVATE benchmark::benchmark)
      rheo_link_included_layers(rheo_bench ${RHEO_BENCH_SOURCES})
    endif()
  endif()
endif()
