# Offscreen tests of the Qt side. Every test runs under QT_QPA_PLATFORM=offscreen, so it
# needs no display.

# ---- figures (ui/figures.h): drawing and exporting the six figures -------------------
add_executable(fpi_figures_tests test_figures.cpp gtest_qt_main.cpp)
target_link_libraries(fpi_figures_tests PRIVATE fpi_figures fpi_core Qt6::Widgets Qt6::Svg
  QCustomPlotQt6::QCustomPlotQt6 GTest::gtest)
target_compile_options(fpi_figures_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(fpi_figures_tests
  TEST_PREFIX ui.figures.
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
add_executable(fpi_sweep_figure_tests test_sweep_figure.cpp gtest_qt_main.cpp)
target_link_libraries(fpi_sweep_figure_tests PRIVATE fpi_figures fpi_core Qt6::Widgets
  QCustomPlotQt6::QCustomPlotQt6 GTest::gtest)
target_compile_options(fpi_sweep_figure_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(fpi_sweep_figure_tests
  TEST_PREFIX ui.figures.
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
add_executable(fpi_tune_figure_tests test_tune_figure.cpp gtest_qt_main.cpp)
target_link_libraries(fpi_tune_figure_tests PRIVATE fpi_figures fpi_core Qt6::Widgets
  QCustomPlotQt6::QCustomPlotQt6 GTest::gtest)
target_compile_options(fpi_tune_figure_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(fpi_tune_figure_tests
  TEST_PREFIX ui.figures.
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
# The animations (ui/animation.h), read back with giflib and, with FFmpeg, libavformat.
add_executable(fpi_animation_tests test_animation.cpp gtest_qt_main.cpp)
target_link_libraries(fpi_animation_tests PRIVATE fpi_animation fpi_figures fpi_core Qt6::Widgets
  QCustomPlotQt6::QCustomPlotQt6 GIF::GIF GTest::gtest)
if(TARGET PkgConfig::FPI_FFMPEG)
  target_link_libraries(fpi_animation_tests PRIVATE PkgConfig::FPI_FFMPEG)
  target_compile_definitions(fpi_animation_tests PRIVATE FPI_TEST_FFMPEG=1)
endif()
target_compile_options(fpi_animation_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(fpi_animation_tests
  TEST_PREFIX ui.animation.
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
# ---- end of figures -----------------------------------------------------------------

# ---- the interactive window (ui/main_window.h): Qt Test, one CTest test per function,
# each bounded by its own TIMEOUT; settings go to a directory of the build tree.
add_executable(fpi_gui_tests test_main_window.cpp)
set_target_properties(fpi_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_gui_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Test
  QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_gui_tests PRIVATE -Wall -Wextra)
set(FPI_GUI_TEST_ENV
  "QT_QPA_PLATFORM=offscreen"
  "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-test-config"
  "HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-test-home"
  "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan-qt.supp")
# Every program that a test labelled `threads` runs: the TSan stage of .ci/run builds this
# target and runs those tests.
add_custom_target(fpi_threads_tests)
if(TARGET fpisim)
  add_dependencies(fpi_threads_tests fpisim)
endif()

# One CTest test per Qt Test function: PREFIX.CASE runs `exe CASE`, bounded by TIMEOUT, with
# LABELS.
function(fpi_add_qt_cases exe prefix timeout labels)
  foreach(case IN LISTS ARGN)
    add_test(NAME ${prefix}.${case} COMMAND ${exe} ${case})
    set_tests_properties(${prefix}.${case} PROPERTIES
      TIMEOUT ${timeout} LABELS "${labels}" ENVIRONMENT "${FPI_GUI_TEST_ENV}")
  endforeach()
endfunction()
# Tests of the window's threads: TSan (label threads) builds and runs them too.
function(fpi_add_qt_test_cases exe prefix timeout)
  add_dependencies(fpi_threads_tests ${exe})
  fpi_add_qt_cases(${exe} ${prefix} ${timeout} "ui;threads" ${ARGN})
endfunction()
# Tests of what the window shows (sizes, text, layout): the default and the ASan builds run
# them, TSan does not build them.
function(fpi_add_qt_layout_cases exe prefix timeout)
  fpi_add_qt_cases(${exe} ${prefix} ${timeout} "ui" ${ARGN})
endfunction()
# ui/background_job.h, the window's one way to compute off the GUI thread (label threads:
# it runs under TSan as well).
add_executable(fpi_background_job_tests test_background_job.cpp)
set_target_properties(fpi_background_job_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_background_job_tests PRIVATE Qt6::Core Qt6::Test)
target_include_directories(fpi_background_job_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fpi_background_job_tests PRIVATE -Wall -Wextra)
fpi_add_qt_test_cases(fpi_background_job_tests ui.backgroundJob 30
    theEndComesOnTheContextsThreadAfterTheWork
    aNewStartDropsTheEndOfTheOldOne
    aStopIsSeenByTheWork
    aJobDestroyedBeforeItsEndIsDeliveredDeliversNothing)
fpi_add_qt_test_cases(fpi_gui_tests ui.window 60
    presetRunCompletesAndCurvesHoldTheRecording
    lSliderRestartsWithADifferentTrajectory
    twinModeDrawsBothControllersFromOneNoiseSequence
    divergingPresetShowsBannerAndKeepsComputedPart
    twinOfADivergingRunStaysReadable
    invalidScenarioFileShowsErrorAndKeepsPrevious
    invalidParameterIsShownInlineWithoutRestart
    pauseResumeAndStop
    closingDuringARunIsClean
    screenshotIsNotBlankAndHasTheWindowSize
    sessionIsRememberedBetweenWindows
    exportsWriteFiles
    plotsZoomPanResetHideCurvesAndReadOut)
# 300 000 cycles, decimated in the window, then computed again for the CSV export.
add_test(NAME ui.window.longRunIsDecimatedKeepsPeaksAndExportsEveryRow
  COMMAND fpi_gui_tests longRunIsDecimatedKeepsPeaksAndExportsEveryRow)
set_tests_properties(ui.window.longRunIsDecimatedKeepsPeaksAndExportsEveryRow PROPERTIES
  TIMEOUT 120 LABELS "ui;threads" ENVIRONMENT "${FPI_GUI_TEST_ENV}")

# Screenshot mode (ui/screenshot.h): the buffer view's last cycle in every screenshot.
add_executable(fpi_screenshot_tests test_screenshot.cpp)
set_target_properties(fpi_screenshot_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_screenshot_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Test
  QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_screenshot_tests PRIVATE -Wall -Wextra)
fpi_add_qt_test_cases(fpi_screenshot_tests ui.screenshot 300
    fiftyScreenshotsInARowShowTheBufferViewsLastCycle
    twinScreenshotShowsTheBufferView
    aPresentationScreenshotShowsEveryChoiceWhole)

# The Hungarian translation: the Language menu, and the translations of core's texts.
add_executable(fpi_language_tests test_language.cpp)
set_target_properties(fpi_language_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_language_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Test
  QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_language_tests PRIVATE -Wall -Wextra)
fpi_add_qt_test_cases(fpi_language_tests ui.language 60
    everyTextOfCoreHasAHungarianTranslation
    unknownLanguageIsRefused
    menuSwitchesTheWindowToHungarianAndBack
    languageSetBeforeTheWindowOpens
    helpPagesHaveTheSameSectionsInBothLanguages
    reviewScreenshotsInHungarian)
# What the window says besides its plots (issue 17): icons of its own, every column of the
# metrics table with three controllers, a divergence told in the chosen language.
add_executable(fpi_window_text_tests test_window_text.cpp)
set_target_properties(fpi_window_text_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_window_text_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Svg Qt6::Test
  QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_window_text_tests PRIVATE -Wall -Wextra)
fpi_add_qt_test_cases(fpi_window_text_tests ui.windowText 60
    iconsAreTheProgramsOwnAndRender
    metricsTableShowsEveryColumnWithThreeControllers
    metricsTableShowsEveryColumnWithThreeControllersInHungarian
    metricsTableShowsEveryColumnOfTwins
    sideDocksCutNothing
    divergenceIsToldInTheChosenLanguage)
# The committed translations/fpilab_hu.ts: complete, and up to date with the sources
# (lupdate over them adds nothing unfinished and drops nothing; core_strings.cpp is what
# tools/core_strings.cpp writes).
add_test(NAME translations.complete
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/translations_check.py
          ${PROJECT_SOURCE_DIR}/translations/fpilab_hu.ts)
add_test(NAME translations.upToDate
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/translations_check.py
          ${PROJECT_SOURCE_DIR}/translations/fpilab_hu.ts --lupdate $<TARGET_FILE:Qt6::lupdate>
          --source-dir ${PROJECT_SOURCE_DIR} --core-strings $<TARGET_FILE:fpi_core_strings>
          --work ${CMAKE_CURRENT_BINARY_DIR}/translations-check)
set_tests_properties(translations.complete translations.upToDate PROPERTIES TIMEOUT 60 LABELS ui)
# Every Qt Test function of these files runs in CTest: named in a list below, or its
# executable run whole (a function left out is never run by CI otherwise).
add_test(NAME ui.everyQtTestFunctionRuns
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_registered.py ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(ui.everyQtTestFunctionRuns PROPERTIES TIMEOUT 30 LABELS ui)

# The real executable's --screenshot (docs/method.md §7), offscreen.
if(TARGET fpisim)
  add_test(NAME ui.window.screenshotCommandLine
    COMMAND ${CMAKE_COMMAND} -DFPISIM=$<TARGET_FILE:fpisim>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot-cli.png
            -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_cli.cmake)
  set_tests_properties(ui.window.screenshotCommandLine PROPERTIES
    TIMEOUT 60 LABELS "ui;threads" ENVIRONMENT "${FPI_GUI_TEST_ENV}")
endif()
# File → Export animation… (ui/animation_dialog.h), read back with giflib.
add_executable(fpi_gui_animation_tests test_animation_window.cpp)
set_target_properties(fpi_gui_animation_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_gui_animation_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Test GIF::GIF)
target_compile_options(fpi_gui_animation_tests PRIVATE -Wall -Wextra)
fpi_add_qt_test_cases(fpi_gui_animation_tests ui.window.animation 60
    exportAnimationWritesTheTwinRunAsItUnfolds
    badValuesAreShownInTheDialog
    theWindowAnswersWhileAnAnimationIsExported
    stopEndsTheExportWithTheFramesSoFar
    theJobWritesTheBytesOfExportAnimation
    aJobStoppedBeforeItsFirstFrameLeavesTheEarlierFile
    aJobDestroyedWhileItRunsLeavesNoFile)
# ---- end of the interactive window --------------------------------------------------

# ---- the stability map in the window, the window against the core, and the stress ---
# One executable each; each Qt Test function is a CTest test of its own.
foreach(exe IN ITEMS map_view determinism stress beyond_window presentation undo buffer_view lectern tune_dialog)
  add_executable(fpi_gui_${exe}_tests test_${exe}.cpp)
  set_target_properties(fpi_gui_${exe}_tests PROPERTIES AUTOMOC ON)
  target_link_libraries(fpi_gui_${exe}_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Test
    QCustomPlotQt6::QCustomPlotQt6)
  target_compile_options(fpi_gui_${exe}_tests PRIVATE -Wall -Wextra)
endforeach()
fpi_add_qt_test_cases(fpi_gui_map_view_tests ui.window.map 120
    mapCellsEqualTheCoreSweep
    clickingACellRunsItsValues
    invalidRangesAreShownInline
    cancellingALargeMapStopsPromptly
    closingDuringAMapComputationIsClean
    twinMetricsShowTheirRatio)
fpi_add_qt_test_cases(fpi_gui_determinism_tests ui.window.determinism 60
    windowRunEqualsHeadlessRun
    twinRunsEqualHeadlessRuns
    savedScenarioReproducesTheRun)
fpi_add_qt_test_cases(fpi_gui_beyond_window_tests ui.window.beyond 60
    kindSwitchRebuildsThePanel
    loadedValuesAreNotClampedByTheEditors
    liveChangeBecomesAnEventAndTheSavedScenarioReproducesTheRun
    aChangeOfAnUnpacedOrFinishedRunRestartsIt
    threeControllersShareNoiseAndDivideByTheNonAdaptive)
fpi_add_qt_test_cases(fpi_gui_presentation_tests ui.window.presentation 60
    fontsAndLinesOfPlotsAndPanelsAreScaled
    onlyTheChosenPlotsAreShownInTheirLayoutAndPages
    aPlotAddedLaterCanBeChosenAndScaled
    theBufferViewMovesFromItsDockIntoACellAndBack
    choicesAreRememberedBetweenSessions
    f11GoesFullScreenAndBack)
fpi_add_qt_layout_cases(fpi_gui_lectern_tests ui.window.lectern 120
    theWindowAt1280x800KeepsEveryDataAreaReadable
    legendsListChannelsAndTheStripNamesControllersOnce
    autoFitsTheWindowAgainOnResizeWithPages
    presentationAtTwiceTheScaleGivesEveryPlot300px
    anExportOfThreeControllersKeepsItsTextInside
    theMetricsOfThreeControllersAreWrittenWhole
    theMetricsTableIsSeenWhole
    theRunToolbarKeepsTheKickInSight)
fpi_add_qt_test_cases(fpi_gui_undo_tests ui.window.undo 60
    aSliderDragIsOneStepThatNamesTheChange
    aPresetLoadIsOneStepBackToTheWholeScenario
    kindsEventsAndMapCellsAreNamedSteps
    undoDuringAPacedRunIsALiveChange)
# Tools ▸ Tune… (ui/tune_dialog.h): core's tune off the GUI thread, Cancel, Apply as one undo step.
fpi_add_qt_test_cases(fpi_gui_tune_dialog_tests ui.window.tune 60
    theDialogsTuneIsCoresTune
    cancelStopsAndKeepsThePointsSoFar
    applyIsOneUndoStep
    invalidInputIsRefusedInline
    thePointsAreDrawnOverAMapOfTheSameKeys
    closingDuringATuneIsClean
    readableInBothLanguages)
fpi_add_qt_test_cases(fpi_gui_buffer_view_tests ui.window.buffer 60
    followsTheRunAndPauseChoosesWithTheSlider
    clickOnATimePlotChoosesTheCycle
    overlaidRunsHaveASelectorAndSayWhyNoRotation
    readableAtTheDefaultSizeAndExportable)
add_dependencies(fpi_threads_tests fpi_gui_stress_tests)
add_test(NAME ui.window.stress COMMAND fpi_gui_stress_tests)
set_tests_properties(ui.window.stress PROPERTIES
  TIMEOUT 300 LABELS "ui;threads;stress" ENVIRONMENT "${FPI_GUI_TEST_ENV}")
# The longest tests start first (CTest orders by COST when it has no timings of its own, as
# in a fresh clone): begun last, each would run on alone at the end of the suite.
set_tests_properties(ui.window.stress PROPERTIES COST 60)
set_tests_properties(ui.screenshot.fiftyScreenshotsInARowShowTheBufferViewsLastCycle PROPERTIES COST 50)
set_tests_properties(ui.window.longRunIsDecimatedKeepsPeaksAndExportsEveryRow PROPERTIES COST 15)
# The monkey (test_monkey.cpp): three seeds, each for a bounded time; under a sanitizer
# longer (its runs are slower there, and what they look for is found there). The regression
# tests of what the monkey found run as ui.monkey.*.
add_executable(fpi_gui_monkey_tests test_monkey.cpp)
set_target_properties(fpi_gui_monkey_tests PROPERTIES AUTOMOC ON)
target_link_libraries(fpi_gui_monkey_tests PRIVATE fpi_gui fpi_figures fpi_core Qt6::Widgets Qt6::Test
  QCustomPlotQt6::QCustomPlotQt6)
target_compile_options(fpi_gui_monkey_tests PRIVATE -Wall -Wextra)
target_compile_definitions(fpi_gui_monkey_tests PRIVATE FPI_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
set(FPI_MONKEY_SECONDS 10)
set(FPI_MONKEY_ANSWER_MS 500)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(FPI_MONKEY_SECONDS 15)
  set(FPI_MONKEY_ANSWER_MS 2000)
endif()
# The monkey's regression tests are window tests, not thread tests: the default and the ASan
# builds run them, TSan (label threads) does not.
set(FPI_MONKEY_CASES
    presentationModeWithEveryDockAnswersInTime
    aPastedMegabyteKeepsTheWindowsWidth
    aWindowWithAFloatingPanelAndATypedValueGoesCleanly
    aWindowWithItsTuneDialogOpenAndATypedValueGoesCleanly
    everyFieldTakesEveryTypedValueWithoutThrowing
    aLanguageSwitchAfterReopeningInPresentationModeKeepsTheWindow
    anEventDialogOpenWhileItsPanelIsRebuiltGoesCleanly
    aRunOfTheLongestBufferHandsOverAfterAFewCycles
    presentationModeAnswersAtEverySizeScaleAndLayout
    waitingPlotsAreDrawnOnePerPassOfTheEventLoop
    presentationModeRunAfterRunKeepsTheAxesPens
    aPastedMegabyteInTheTuneDialogIsRefusedInTime
    aMapOfManyCellsShowsItsCountAtTheDrawingPace
    aResizeWhileThePlotsAreLaidOutWaitsForTheirLayout)
fpi_add_qt_cases(fpi_gui_monkey_tests ui.monkey 60 "ui;monkey" ${FPI_MONKEY_CASES})
# Presentation mode at every size, scale and layout: bound as the seeds are (the time is the
# GUI thread's CPU time, and machines differ in speed).
set_tests_properties(ui.monkey.presentationModeAnswersAtEverySizeScaleAndLayout PROPERTIES
  TIMEOUT 300 COST 30 ENVIRONMENT "${FPI_GUI_TEST_ENV};FPI_MONKEY_CTEST_ANSWER_MS=${FPI_MONKEY_ANSWER_MS}")
# So are the replayed lists and the tests that time an answer.
foreach(case IN ITEMS presentationModeRunAfterRunKeepsTheAxesPens aPastedMegabyteInTheTuneDialogIsRefusedInTime)
  set_tests_properties(ui.monkey.${case} PROPERTIES
    ENVIRONMENT "${FPI_GUI_TEST_ENV};FPI_MONKEY_CTEST_ANSWER_MS=${FPI_MONKEY_ANSWER_MS}")
endforeach()
foreach(seed IN ITEMS 1 2 3)
  # The user's FPI_MONKEY_SEED and FPI_MONKEY_SECONDS come before these (test_monkey.cpp):
  # `FPI_MONKEY_SEED=S FPI_MONKEY_SECONDS=600 ctest -R monkey` runs seeds S, S + 1, S + 2 for
  # 600 s each (the timeout allows that, and the end: the last run saved and run again).
  add_test(NAME ui.monkey.seed${seed} COMMAND fpi_gui_monkey_tests randomActionsKeepTheWindowWhole)
  set_tests_properties(ui.monkey.seed${seed} PROPERTIES
    TIMEOUT 1000 COST 40 LABELS "ui;monkey"
    ENVIRONMENT "${FPI_GUI_TEST_ENV};FPI_MONKEY_CTEST_SEED=${seed};FPI_MONKEY_CTEST_SECONDS=${FPI_MONKEY_SECONDS};FPI_MONKEY_CTEST_ANSWER_MS=${FPI_MONKEY_ANSWER_MS}")
endforeach()
# ---- end of the map, determinism and stress tests -----------------------------------

# The window tests' precompiled header, made here (cmake/PrecompiledHeaders.cmake).
fpi_precompiled_headers_qt_test()
