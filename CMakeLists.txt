cmake_minimum_required(VERSION 3.20)
project(houle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -fno-math-errno: std::sqrt need not set errno, so the pair loop (sqrt in the flux) vectorises.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -march=native -fno-math-errno")
# -mtune-ctrl=use_gather: GCC's tuning emulates vector gathers with scalar loads on recent Intel
# CPUs; the pair loop's exponential table is a gather, 5-8 % faster as vgatherqpd on the machine
# of docs/performance.md (Third round). Drop it on CPUs whose microcode makes gathers slow (GDS).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  string(APPEND CMAKE_CXX_FLAGS_RELEASE " -mtune-ctrl=use_gather")
endif()

option(HOULE_BUILD_TESTS "Build the unit and regression tests" ON)
option(HOULE_BUILD_BENCH "Build the benchmarks" ON)
option(HOULE_BUILD_FUZZ "Build the libFuzzer targets (clang; make fuzz)" OFF)
option(HOULE_WITH_MPI "Run on several processes with MPI when an MPI library is found" ON)

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
# cairo (Debian libcairo2-dev) draws the frames of `houle render`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# CGAL (Debian libcgal-dev, header-only) answers the geometry queries of the solids
# (src/boundary/solid.cpp, its only user): point in polygon or closed mesh, nearest surface point.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
# pugixml (Debian libpugixml-dev) parses the XML of the .vtu/.pvtu/.pvd files houle reads back;
# zlib computes the checkpoints' CRC-32 and compresses the snapshots' appended data.
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
# MPI (docs/cluster.md): optional; without it houle runs on one process, the same code path.
# MPI found or said loudly: without it the MPI tests (label mpi) are not built. Where MPI must be
# there (CI, HOULE_REQUIRE_MPI=ON or the environment variable of that name set), its absence is an
# error instead of a silently shorter test suite.
option(HOULE_REQUIRE_MPI "Fail the configure step when MPI is not found" OFF)
if(DEFINED ENV{HOULE_REQUIRE_MPI} AND NOT "$ENV{HOULE_REQUIRE_MPI}" STREQUAL "0")
  set(HOULE_REQUIRE_MPI ON)
endif()
if(HOULE_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(NOT MPI_CXX_FOUND)
  if(HOULE_REQUIRE_MPI)
    message(FATAL_ERROR "MPI is required (HOULE_REQUIRE_MPI) but was not found"
      ": install libopenmpi-dev openmpi-bin (make deps) or configure "
      "with -DHOULE_WITH_MPI=ON")
  endif()
  message(WARNING "MPI not found or HOULE_WITH_MPI=OFF: houle builds for one process and the MPI "
    "tests (ctest label mpi: parallel runs against serial, restarts across process counts, "
    "rebalancing, the wave flume on 2 processes) are NOT part of this test suite. Install "
    "libopenmpi-dev openmpi-bin (make deps) to build them.")
endif()

# Version and git revision, recorded in run.json.
execute_process(COMMAND git rev-parse --short HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE HOULE_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HOULE_GIT_REVISION)
  set(HOULE_GIT_REVISION "unknown")
endif()
configure_file(src/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/houle/version.hpp @ONLY)

set(HOULE_WARNINGS -Wall -Wextra -Wpedantic)

# The library: everything but the command-line front end.
file(GLOB_RECURSE HOULE_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER HOULE_LIB_SOURCES EXCLUDE REGEX "/src/app/")
# CGAL's target adds -frounding-math (its exact predicates need it) to whoever compiles with it:
# only solid.cpp does, in an object library of its own, so that the solver's loops keep their
# usual floating-point optimisation; the library links CGAL's libraries only.
list(FILTER HOULE_LIB_SOURCES EXCLUDE REGEX "/src/boundary/solid\\.cpp$")
add_library(houle_geometry OBJECT ${CMAKE_SOURCE_DIR}/src/boundary/solid.cpp)
target_include_directories(houle_geometry PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(houle_geometry PRIVATE ${HOULE_WARNINGS})
target_link_libraries(houle_geometry PRIVATE CGAL::CGAL fmt::fmt)
add_library(houle_lib STATIC ${HOULE_LIB_SOURCES} $<TARGET_OBJECTS:houle_geometry>)
target_include_directories(houle_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(houle_lib PRIVATE ${HOULE_WARNINGS})
target_link_libraries(houle_lib PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus fmt::fmt
  nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_link_libraries(houle_lib PRIVATE pugixml::pugixml ZLIB::ZLIB)
# CGAL's libraries only (its target's compile options stay with houle_geometry).
find_package(Threads REQUIRED)
target_link_libraries(houle_lib PRIVATE ${GMPXX_LIBRARIES} ${MPFR_LIBRARIES} ${GMP_LIBRARIES}
  Threads::Threads)
if(MPI_CXX_FOUND)
  target_link_libraries(houle_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(houle_lib PRIVATE HOULE_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()

file(GLOB HOULE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(houle ${HOULE_APP_SOURCES})
target_compile_options(houle PRIVATE ${HOULE_WARNINGS})
target_link_libraries(houle PRIVATE houle_lib CLI11::CLI11)
# `houle validate NAME` runs the module houle_tools.validation.NAME of the Python tools, which it
# finds (docs/running.md, "Python tools") through --tools, HOULE_TOOLS, PREFIX/share/houle/python
# of an install, or the link `python` next to the executable: here, to the source tree's python/.
# (An in-source build has the folder itself there.) The install keeps the layout the lookup and
# the drivers expect: bin/houle, share/houle/python/houle_tools, share/houle/cases.
if(NOT CMAKE_BINARY_DIR STREQUAL CMAKE_SOURCE_DIR)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/python ${CMAKE_BINARY_DIR}/python SYMBOLIC)
endif()
install(TARGETS houle RUNTIME DESTINATION bin)
install(DIRECTORY python/houle_tools DESTINATION share/houle/python PATTERN __pycache__ EXCLUDE)
install(DIRECTORY cases DESTINATION share/houle)

if(HOULE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB HOULE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(houle_tests ${HOULE_TEST_SOURCES})
  target_compile_options(houle_tests PRIVATE ${HOULE_WARNINGS})
  target_link_libraries(houle_tests PRIVATE houle_lib GTest::gtest GTest::gtest_main pugixml::pugixml
    ZLIB::ZLIB)
  target_compile_definitions(houle_tests PRIVATE
    HOULE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HOULE_BINARY="$<TARGET_FILE:houle>")
  add_dependencies(houle_tests houle)
  gtest_discover_tests(houle_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # The category of each discovered test (theory, conservation, regression, interface), read by
  # ctest after the discovered tests; `make test` prints the count per category.
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_SOURCE_DIR}/tests/categories.cmake)
  # The Python tools (python/houle_tools, docs/running.md) run as modules of their package.
  set(HOULE_PY ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_SOURCE_DIR}/python /usr/bin/python3 -m)
  # Quick validations (docs/validation/): each driver exits non-zero when a target is missed.
  # They run through `houle validate NAME`, the documented command.
  add_test(NAME validation.wave_flume_quick
    COMMAND $<TARGET_FILE:houle> validate wave-flume --quick --threads 1
      --out ${CMAKE_BINARY_DIR}/validation/wave-flume-quick)
  set_tests_properties(validation.wave_flume_quick PROPERTIES TIMEOUT 1200 COST 1000
    LABELS "theory;validation")
  # The damping zone's reflection (docs/validation/wave-flume.md): the quick mode's wave and dx on
  # a working section of 2 L, run until the reflected window holds 3 periods; fails unless K_r
  # (Mansard & Funke) < 5 %. 154 s of CPU on one thread (290 s of wall time on a shared machine).
  add_test(NAME validation.wave_flume_reflection
    COMMAND $<TARGET_FILE:houle> validate wave-flume --reflection-check --threads 1
      --out ${CMAKE_BINARY_DIR}/validation/wave-flume-reflection)
  set_tests_properties(validation.wave_flume_reflection PROPERTIES TIMEOUT 1200 COST 900
    LABELS "theory;validation")
  # Quick solitary-wave validation (docs/validation/solitary.md): one run of
  # cases/solitary_wall_2d.toml on one thread; exits non-zero when a target is missed.
  add_test(NAME validate_solitary_quick
    COMMAND ${HOULE_PY} houle_tools.validation.solitary --quick --threads 1
      --houle $<TARGET_FILE:houle> --out ${CMAKE_BINARY_DIR}/validation/solitary-quick)
  set_tests_properties(validate_solitary_quick PROPERTIES TIMEOUT 1800 LABELS "theory;validation")
  # Quick triangular-jet validation (docs/validation/triangular-jet.md): one angle, coarse; it
  # checks the scatter of the wall pressure peaks, wall impulse = momentum loss, the peak against the
  # water-hammer pressure and a regression band on it.
  add_test(NAME validation.triangular_jet_quick
    COMMAND $<TARGET_FILE:houle> validate triangular-jet --quick
      --out ${CMAKE_BINARY_DIR}/validation/triangular-jet-quick)
  set_tests_properties(validation.triangular_jet_quick PROPERTIES TIMEOUT 600
    LABELS "theory;validation")
  # The tests of the Python tools (python/tests, pytest; docs/testing.md): one ctest test per file,
  # python.NAME for python/tests/test_NAME.py, each with its category. pytest is required, not
  # optional: without it these tests fail ("No module named pytest"); `make deps` installs it.
  execute_process(COMMAND /usr/bin/python3 -c "import pytest" RESULT_VARIABLE houle_no_pytest
    OUTPUT_QUIET ERROR_QUIET)
  if(houle_no_pytest)
    message(WARNING "/usr/bin/python3 has no pytest: the python.* tests will fail. Install it with "
      "`make deps` (Debian package python3-pytest).")
  endif()
  set(houle_pytest_files "")
  function(houle_pytest name label)
    add_test(NAME python.${name}
      COMMAND /usr/bin/python3 -m pytest -q -rs ${CMAKE_SOURCE_DIR}/python/tests/test_${name}.py
        --houle $<TARGET_FILE:houle>)
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 300 LABELS ${label})
    set(houle_pytest_files ${houle_pytest_files} test_${name}.py PARENT_SCOPE)
  endfunction()
  # The CSV reader (houle_tools/csv_reader.py): every malformed file is an error naming the file
  # and the line; series houle wrote (results/) read back to the same numbers.
  houle_pytest(csv_reader interface)
  # Study files of `houle validate focused --study` (docs/validation/solitary.md): the reader's
  # messages for bad input and the runner's checks.
  houle_pytest(study interface)
  # The breaking rules of houle_tools.validation.focused (overturned columns, the impact type) on
  # synthetic inputs whose answer is known.
  houle_pytest(focused_breaking theory)
  # The wave theory of the tools (houle_tools/wave_theory.py) against its relations, the C++
  # figures in results/ and the seed's Figure 2.
  houle_pytest(wave_theory theory)
  # Running houle from the tools: `houle check --json` read back, a refused case, run_quiet and
  # run_logged.
  houle_pytest(runner interface)
  # The snapshot reader (houle_tools/vtu_reader.py) on a short run houle wrote.
  houle_pytest(vtu_reader interface)
  # VTK's own readers on every kind of file a run writes (.vtu raw and compressed, 2D and 3D,
  # .pvtu of 2 processes, .pvd), and a corrupted header they must refuse. Reported as skipped
  # (with the reason) only where VTK's Python bindings are missing; `make deps` installs them.
  houle_pytest(vtk_reads_output interface)
  # The readings of the dam-break impact driver (arrival, first-impact peaks, quasi-steady
  # pressure, ratios) on synthetic runs whose answer is known.
  houle_pytest(dam_break_impact theory)
  # The side-by-side timing of houle_tools.bench.compare with stand-ins for the two programs:
  # the alternation and the arguments each gets (no time is asserted).
  houle_pytest(bench_compare interface)
  set_tests_properties(python.vtk_reads_output PROPERTIES
    SKIP_REGULAR_EXPRESSION "VTK's Python bindings .* are not installed")
  if(MPI_CXX_FOUND)
    set_tests_properties(python.vtk_reads_output PROPERTIES
      ENVIRONMENT "HOULE_MPIEXEC=${MPIEXEC_EXECUTABLE}")
  endif()
  file(GLOB houle_pytest_found RELATIVE ${CMAKE_SOURCE_DIR}/python/tests CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/python/tests/test_*.py)
  foreach(f IN LISTS houle_pytest_found)
    if(NOT f IN_LIST houle_pytest_files)
      message(FATAL_ERROR "python/tests/${f} is not registered: add a houle_pytest() line for it "
        "in CMakeLists.txt with its category (docs/testing.md)")
    endif()
  endforeach()
  # A tiny end-to-end study: two coarse runs of cases/focused_wall_2d.toml at once, analysed and
  # tabulated (study.md, study.csv, the plot); fails if a run or its analysis fails or a check of
  # houle_tools.validation.focused's check_study() does not hold (one table row per grid point,
  # study.csv = study.md, the focus distance and time given to the paddle, the impact found, the
  # peak pressure below the water-hammer bound).
  add_test(NAME validation.focused_study_tiny
    COMMAND ${HOULE_PY} houle_tools.validation.focused
      --study ${CMAKE_SOURCE_DIR}/tests/studies/focused_tiny.toml --houle $<TARGET_FILE:houle>
      --out ${CMAKE_BINARY_DIR}/validation/focused-study-tiny)
  set_tests_properties(validation.focused_study_tiny PROPERTIES TIMEOUT 600
    LABELS "interface;validation")
  # Parallel runs against the serial run, particle by particle (docs/cluster.md).
  if(MPI_CXX_FOUND)
    function(houle_mpi_test case)
      get_filename_component(name ${case} NAME)
      houle_mpi_test_named(${name} ${case} ${ARGN})
    endfunction()
    function(houle_mpi_test_named name case)
      add_test(NAME mpi.${name}
        COMMAND ${HOULE_PY} houle_tools.mpi_compare
          --houle $<TARGET_FILE:houle> --mpiexec ${MPIEXEC_EXECUTABLE}
          --case ${CMAKE_SOURCE_DIR}/${case}.toml
          --out ${CMAKE_BINARY_DIR}/mpi-compare/${name} --processes 1 2 3 ${ARGN})
      set_tests_properties(mpi.${name} PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
        LABELS "conservation;mpi"
        ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
    endfunction()
    houle_mpi_test(cases/hydrostatic_tank_2d)
    # Slabs recut every 10 steps whatever the imbalance (threshold 1): the comparison holds with
    # bounds that move.
    houle_mpi_test(cases/dam_break_2d --set output.forces=true --expect-rebalance
      --set parallel.rebalance_interval=10 --set parallel.rebalance_threshold=1)
    houle_mpi_test(tests/mpi/shaken_tank_2d)
    # The particle shift reads the free-surface class of its neighbours: the halo doubles (with
    # the default scheme, which alone would not), and the parallel runs must still match the
    # serial one (400 steps: the front has left the column), the shift's energy of both zones
    # (the tangential band shifts the surface too) included.
    houle_mpi_test_named(dam_break_2d_shifted cases/dam_break_2d --steps 400
      --set scheme.shifting=2 --set "scheme.shifting_surface=\"tangential\"")
    # Fixed wall particles take their values from the fluid within the support: the halo doubles,
    # and the walls' particles near each slab are that process's.
    houle_mpi_test_named(dam_break_2d_wall_particles cases/dam_break_2d --steps 400
      --set "scheme.wall_model=\"particles\"" --set output.forces=true)
    # Migration across fixed slab bounds (rebalancing would move the bounds with the block).
    houle_mpi_test(tests/mpi/moving_block_2d --steps 60 --expect-migration
      --set parallel.rebalance_interval=0)
    # The first slab drains: with rebalancing off it ends empty; with it on (a check every 10
    # steps) the bounds follow the block and every process keeps particles.
    houle_mpi_test(tests/mpi/piston_block_2d --steps 320 --expect-migration --expect-empty-slab
      --set parallel.rebalance_interval=0)
    houle_mpi_test_named(piston_block_2d_rebalanced tests/mpi/piston_block_2d --steps 320
      --expect-migration --expect-rebalance --expect-balance-gain
      --set parallel.rebalance_interval=10)
    # Processes that own no particle from t = 0: a column two particles wide on 3 processes
    # (the middle slab has no width), one particle wide (the root starts empty on 2 and 3).
    houle_mpi_test(tests/mpi/narrow_column_2d --steps 100 --expect-empty-start)
    houle_mpi_test(tests/mpi/water_sheet_2d --steps 100 --expect-migration --expect-empty-start)
    # 3D, coarse: a dam break (1000 particles) with the wall forces, a sliding block (migration
    # across fixed bounds).
    houle_mpi_test(cases/dam_break_3d --set simulation.dx=0.02 --set output.forces=true)
    houle_mpi_test(tests/mpi/moving_block_3d --steps 60 --expect-migration
      --set parallel.rebalance_interval=0)
    # Checkpoints written and read on other numbers of processes, and interrupts.
    function(houle_mpi_restart_test_named name scenario case)
      add_test(NAME mpi.${scenario}.${name}
        COMMAND ${HOULE_PY} houle_tools.mpi_restart
          --houle $<TARGET_FILE:houle> --mpiexec ${MPIEXEC_EXECUTABLE}
          --case ${CMAKE_SOURCE_DIR}/${case}.toml
          --out ${CMAKE_BINARY_DIR}/mpi-${scenario}/${name} --scenario ${scenario} ${ARGN})
      set_tests_properties(mpi.${scenario}.${name} PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
        LABELS "conservation;mpi"
        ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
    endfunction()
    function(houle_mpi_restart_test scenario case)
      get_filename_component(name ${case} NAME)
      houle_mpi_restart_test_named(${name} ${scenario} ${case} ${ARGN})
    endfunction()
    # Rebalanced every 4 steps: a restart on as many processes keeps the rebalanced slabs.
    houle_mpi_restart_test(restart cases/dam_break_2d --set parallel.rebalance_interval=4
      --set parallel.rebalance_threshold=1)
    houle_mpi_restart_test(interrupt cases/dam_break_2d --steps 300 --set simulation.dx=0.015)
    # With the particle shift (both zones): its energy, summed over the processes at every step,
    # continues from a checkpoint written on other numbers of processes.
    houle_mpi_restart_test_named(dam_break_2d_shifted restart cases/dam_break_2d
      --set scheme.shifting=2 --set "scheme.shifting_surface=\"tangential\"")
    # 3D: checkpointed on 2 processes, continued on 3, on 1 and on 2 (coarse: 1000 particles).
    houle_mpi_restart_test(restart cases/dam_break_3d --set simulation.dx=0.02 --pairs 2:3 2:1 2:2)
    # The kick-drift-kick integrator runs on one process so far: on two, a case error (exit 2)
    # naming the key and the integrators that run there, and nothing written.
    add_test(NAME mpi.kdk_refused
      COMMAND ${MPIEXEC_EXECUTABLE} -np 2 $<TARGET_FILE:houle> run
        ${CMAKE_SOURCE_DIR}/cases/dam_break_2d.toml --out ${CMAKE_BINARY_DIR}/mpi-kdk-refused
        --set "simulation.integrator=\"kdk\"" --set simulation.t_end=0.001)
    set_tests_properties(mpi.kdk_refused PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
      LABELS "interface;mpi"
      PASS_REGULAR_EXPRESSION "integrator = \"kdk\" runs on one process so far.*valid integrators are \"rk3\" and \"rk2\""
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
    # The quick wave-flume validation on 2 processes (about 13 000 steps): its table against that
    # of the serial validation.wave_flume_quick (the fixture), every figure to 5e-3 relative.
    set_tests_properties(validation.wave_flume_quick PROPERTIES FIXTURES_SETUP wave_flume_quick)
    add_test(NAME validation.wave_flume_quick_mpi2
      COMMAND $<TARGET_FILE:houle> validate wave-flume --quick --threads 1 --mpi 2
        --mpiexec ${MPIEXEC_EXECUTABLE} --out ${CMAKE_BINARY_DIR}/validation/wave-flume-quick-np2
        --compare-with ${CMAKE_BINARY_DIR}/validation/wave-flume-quick)
    set_tests_properties(validation.wave_flume_quick_mpi2 PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE
      FIXTURES_REQUIRED wave_flume_quick LABELS "conservation;mpi;validation"
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
  endif()
  # Every test registered here carries one category label (docs/testing.md); the discovered gtest
  # tests get theirs from tests/categories.cmake.
  get_property(houle_ctests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS houle_ctests)
    get_test_property(${t} LABELS labels)
    set(n 0)
    foreach(category theory conservation regression interface)
      if(category IN_LIST labels)
        math(EXPR n "${n} + 1")
      endif()
    endforeach()
    if(NOT n EQUAL 1)
      message(FATAL_ERROR "test ${t} must carry exactly one of the labels theory, conservation, "
        "regression, interface (docs/testing.md); it has: ${labels}")
    endif()
  endforeach()
endif()

if(HOULE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB HOULE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_executable(houle_bench ${HOULE_BENCH_SOURCES})
  target_compile_options(houle_bench PRIVATE ${HOULE_WARNINGS})
  target_link_libraries(houle_bench PRIVATE houle_lib benchmark::benchmark)
  # MPI latency and bandwidth for the efficiency model (houle_tools.bench.mpi_scaling, make
  # bench-mpi).
  if(MPI_CXX_FOUND)
    add_executable(houle_mpi_pingpong bench/mpi/pingpong.cpp)
    target_compile_options(houle_mpi_pingpong PRIVATE ${HOULE_WARNINGS})
    target_compile_definitions(houle_mpi_pingpong PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
    target_link_libraries(houle_mpi_pingpong PRIVATE MPI::MPI_CXX)
  endif()
endif()

if(HOULE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
