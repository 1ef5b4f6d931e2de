# The category of every test (docs/testing.md): read by ctest after the discovered gtest tests, it
# gives each one the label of the first pattern its name matches, so `make test` prints the count
# per category (ctest's label summary). A test that matches no pattern stops ctest with its name:
# every new test is put in a category here.
#   theory        against an analytic solution or a published value, with a stated tolerance
#   conservation  a conservation law or an exact identity (antisymmetry, brute force, bit-for-bit
#                 restart, the same particles on any number of threads or processes)
#   regression    a bound labelled as a regression band: the figure measured at a commit, not a
#                 target the physics must reach
#   interface     what the user sees: case files, errors and exit codes, outputs, restarts, plots
set(houle_test_categories
  # Regression bands first (a test of a theory suite may be one).
  "^(HydrostaticTank\\.LongRunDrift|DamBreak\\.OverAnObstacle|StandingWave\\.TangentialSurfaceShiftFeedsTheWave)" regression
  # Conservation laws and exact identities.
  "^(HydrostaticTank\\.EnergyDoesNotGrow|StandingWave\\.LinearJumpEnergyBudget)" conservation
  "^(MomentumTest|SymmetricPairLoopTest|WallForceTest|Determinism|EmptySlabs|SlabDecomposition|Rebalance|CellGridTest|Restart)[./]" conservation
  "^(RusanovTest\\.FluxIsConservative|WallForce\\.StageWeights)" conservation
  "^EnergyBudget\\.(WaveFlumeDamping|ClosedStillTank|SafeguardKick|ParticleShiftEnergy|ShiftEnergyIsTheEnergy)" conservation
  "^EnergyBudget\\.ShakenTank" theory
  "^EnergyBudget\\.Check" interface
  "^(PressureProbe|ProbeFilter)\\." theory
  "^ProbeKeys\\." interface
  # Theory: analytic solutions, published values, properties of an operator.
  "^(Kernel|SolidTest|SphOperatorsTest|TaitEosTest|Wave(Dispersion|Piston|Stokes|Analysis|Flume)|Solitary|Piston|SmoothRamp|TimeSeriesMotion\\.(Passes|Interpolates))" theory
  "^(HydrostaticTank|StandingWave|DamBreak|WallGap|Foreshore|ShakenTank|ReflectionAnalysis|FlumeAnalysis|RusanovTest|FluxReconstructionTest|DeltaSphTest|RiemannTest|ParticleShiftTest|WallParticlesTest|GhostTest|GhostWallMotionTest|DampingZone|WallForce|SurfaceGauge(Test)?|TimeStep(Test)?|IntegratorOrder(Test)?)[./]" theory
  # Interface.
  "^(RunHealth|MemoryEstimate|WallMesh|CaseFile|CaseFileRegressions|CheckpointFile|CheckpointStore|Crc32|Cli|CliRestart|CliRunFolder|CliSolitary|CsvSeries|DampingKeys|WaveMakerKeys|TimeSeriesMotion|Pvtu|PvdReader|PvdSeries|VtuReader|VtuWriter|ColourMap|RenderFrame|RenderSeries|RenderCli|WallLines|SnapshotSchedule|SampleSchedule)[./]" interface
  # Parameterised suites: INSTANTIATE_TEST_SUITE_P(prefix, Suite, ...) names them prefix/Suite.
  "^Cli/ShippedCase\\." interface
  "^SolitaryAmplitudes/SolitaryGoring\\." theory)

foreach(test_name IN LISTS houle_tests_TESTS)
  set(found "")
  list(LENGTH houle_test_categories n)
  math(EXPR last "${n} - 1")
  foreach(k RANGE 0 ${last} 2)
    math(EXPR kl "${k} + 1")
    list(GET houle_test_categories ${k} pattern)
    list(GET houle_test_categories ${kl} label)
    if(test_name MATCHES "${pattern}")
      set(found ${label})
      break()
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "test ${test_name} has no category: add a pattern for it in "
                        "tests/categories.cmake (docs/testing.md)")
  endif()
  set_tests_properties("${test_name}" PROPERTIES LABELS ${found})
endforeach()
