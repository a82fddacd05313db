# Smoke tests of the `ergopark` binary: exit codes, what it prints, what it writes (label "cli").
# Each test runs run_cli.cmake, which executes the binary once and checks the expectations passed as -D
# options (see the top of run_cli.cmake).
set(ERGOPARK_RUN_CLI "${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake")
set(ERGOPARK_PAPER "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml")
set(ERGOPARK_BAD "${PROJECT_SOURCE_DIR}/tests/data/bad")
set(ERGOPARK_CLI_OUT "${CMAKE_CURRENT_BINARY_DIR}/out")

function(ergopark_cli_test name)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DERGOPARK=$<TARGET_FILE:ergopark>" ${ARGN} -P "${ERGOPARK_RUN_CLI}")
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

ergopark_cli_test(help -DARGS=--help -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=ensemble@@check@@Usage")
ergopark_cli_test(version -DARGS=--version -DEXPECT_EXIT=0 "-DSTDOUT_EXACT=ergopark 0.1.0")
ergopark_cli_test(no_subcommand -DARGS= -DEXPECT_EXIT=2 -DSTDERR_LINES=1)
ergopark_cli_test(unknown_option "-DARGS=check|${ERGOPARK_PAPER}|--frobnicate" -DEXPECT_EXIT=2 -DSTDERR_LINES=1)

# The paper's gains: Theorem 1's precondition holds, and the linearised closed loop is unstable (it herds).
ergopark_cli_test(check_paper "-DARGS=check|${ERGOPARK_PAPER}" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=is valid: 100 drivers in 2 classes, 2 suburbs@@Theorem 1 precondition.*: holds@@loop gain 25.9@@Linearised closed loop: UNSTABLE.*swings of about"
                  "-DSTDERR_REGEX=linearised closed loop is unstable")
ergopark_cli_test(check_paper_tuned "-DARGS=check|${PROJECT_SOURCE_DIR}/scenarios/paper-tuned.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=Theorem 1 precondition.*: holds@@Linearised closed loop: stable, predicted spread 1.[12][0-9] times the floor@@leaves at most 2 % of any model error@@the City liked 1 more by every class: at a constant pi\\* -11.5 / -6.98; this loop -0.21 / -0.15")
ergopark_cli_test(check_three_suburbs "-DARGS=check|${PROJECT_SOURCE_DIR}/scenarios/three-suburbs.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=electric: north 24.1 %, east 41.3 %, south 20.4 %, city 14.2 %\n@@Theorem 1 precondition.*: holds@@Linearised closed loop: stable@@leaves at most 2 % of any model error"
                  -DSTDERR_LINES=0)
# A money unit (currency): amounts are stated in it, in check and in the comparison; a bad one is refused.
ergopark_cli_test(check_currency "-DARGS=check|${PROJECT_SOURCE_DIR}/tests/data/priced_in_chf.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=north: pi\\* = 1.019 CHF; sensitivity dE\\[y\\]/dpi = 106.7 vehicles per CHF")
set(chf_out "${ERGOPARK_CLI_OUT}/compare_chf")
ergopark_cli_test(compare_currency "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/priced_in_chf.yaml|--out|${chf_out}|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${chf_out}"
                  "-DFILE_REGEX=${chf_out}/comparison.md=incentive paid, CHF.*paid per car kept out of the city, CHF")
ergopark_cli_test(check_json_currency "-DARGS=check|${PROJECT_SOURCE_DIR}/tests/data/priced_in_chf.yaml|--json" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=\"money_unit\": \"CHF\"")
ergopark_cli_test(check_bad_currency "-DARGS=check|${ERGOPARK_BAD}/bad_currency.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=bad_currency.yaml:5:11: currency: expected a money unit such as EUR or CHF")
# A compare --overwrite into the folder of an earlier one (SUMO: a day costs seconds) keeps its none when
# nothing none reads changed (here only the policies compared), and says so; with another seed none runs again.
set(reuse_out "${ERGOPARK_CLI_OUT}/compare_reuse")
set(reuse_args "compare|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${reuse_out}|--runs|1|--days|2|--quiet")
ergopark_cli_test(compare_reuse_first "-DARGS=${reuse_args}" -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${reuse_out}"
                  "-DSTDERR_REGEX=results in [^ ]*/none \\(stats.csv" "-DEXPECT_FILES=${reuse_out}/none/baseline.json")
ergopark_cli_test(compare_reuse_kept "-DARGS=${reuse_args}|--overwrite|--policies|controlled"
                  -DEXPECT_EXIT=0 "-DSTDERR_REGEX=none: kept from the earlier compare in [^ ]*compare_reuse \\(1 run;"
                  "-DFILE_REGEX=${reuse_out}/comparison.md=\\| controlled \\|")
ergopark_cli_test(compare_reuse_other_seed "-DARGS=${reuse_args}|--overwrite|--seed|2"
                  -DEXPECT_EXIT=0 "-DSTDERR_REGEX=results in [^ ]*/none \\(stats.csv")
set_tests_properties(cli.compare_reuse_first PROPERTIES FIXTURES_SETUP reuse_first LABELS "cli;sumo")
set_tests_properties(cli.compare_reuse_kept PROPERTIES FIXTURES_REQUIRED reuse_first FIXTURES_SETUP reuse_kept LABELS "cli;sumo")
set_tests_properties(cli.compare_reuse_other_seed PROPERTIES FIXTURES_REQUIRED "reuse_first;reuse_kept" LABELS "cli;sumo")
ergopark_cli_test(check_json "-DARGS=check|${ERGOPARK_PAPER}|--json" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=\"theorem1_precondition\": true@@\"stable\": false@@\"operating_incentive\": 5.10")

# tune writes the scenario with only the controllers (and the filters' start) changed; what it wrote
# checks as stable. Bad goals fail before anything is written.
set(tuned "${ERGOPARK_CLI_OUT}/tune/paper-tuned.yaml")
ergopark_cli_test(tune "-DARGS=tune|${ERGOPARK_PAPER}|--out|${tuned}" -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${tuned}"
                  "-DSTDOUT_REGEX=loop gain g = kappa J_jj = 0.53@@stable, predicted spread 1.20@@at most 2 % of a model error left in any direction"
                  "-DFIRST_LINE=${tuned}=# yaml-language-server: $schema=schema/scenario.schema.json"
                  "-DFILE_REGEX=${tuned}=controller: {type: lag, alpha: 0, beta: 0.9927[0-9]+, kappa: 0.0030[0-9]+, feedforward: 5.10[0-9]+}")
# A stricter steady-error goal moves beta nearer 1 and says what a model error of 1.5 utils leaves.
ergopark_cli_test(tune_steady_error "-DARGS=tune|${ERGOPARK_PAPER}|--out|${ERGOPARK_CLI_OUT}/tune/strict.yaml|--steady-error|0.5|--model-error|1.5"
                  -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=at most 0.5 % of a model error@@pi\\* \\+ 0.998[0-9]+ \\(pi@@the City liked 1.5 more by every class: at a constant pi")
ergopark_cli_test(tune_pi "-DARGS=tune|${ERGOPARK_PAPER}|--out|${ERGOPARK_CLI_OUT}/tune/pi.yaml|--type|pi|--settle|5|--spread|1.4"
                  -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=settling within 5 steps" "-DSTDERR_REGEX=pole at 1"
                  "-DFILE_REGEX=${ERGOPARK_CLI_OUT}/tune/pi.yaml=controller: {type: pi, kp: 0, ki: ")
# check says that an integrator trades Theorem 1's guarantee for no steady error.
ergopark_cli_test(check_integrator "-DARGS=check|${ERGOPARK_CLI_OUT}/tune/pi.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=does NOT hold@@suburb1, suburb2: an integrator, pole at 1: no steady error@@leaves at most 0 % of any model error")
set_tests_properties(cli.tune_pi PROPERTIES FIXTURES_SETUP tuned_pi)
set_tests_properties(cli.check_integrator PROPERTIES FIXTURES_REQUIRED tuned_pi)
set(tune_bad "${ERGOPARK_CLI_OUT}/tune_bad/t.yaml")
ergopark_cli_test(tune_bad_spread "-DARGS=tune|${ERGOPARK_PAPER}|--out|${tune_bad}|--spread|0.9" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=1 "-DSTDERR_REGEX=--spread: expected a spread above 1" "-DREMOVE_FIRST=${tune_bad}"
                  "-DEXPECT_ABSENT=${tune_bad}")
ergopark_cli_test(tune_bad_steady_error "-DARGS=tune|${ERGOPARK_PAPER}|--out|${tune_bad}|--steady-error|100" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=1 "-DSTDERR_REGEX=--steady-error: expected a percentage above 0 and below 100" "-DEXPECT_ABSENT=${tune_bad}")
ergopark_cli_test(tune_identify_abstract "-DARGS=tune|${ERGOPARK_PAPER}|--out|${tune_bad}|--identify|8" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=1 "-DSTDERR_REGEX=--identify: expected a SUMO scenario" "-DEXPECT_ABSENT=${tune_bad}")

# A bad scenario: exit 2 and one stderr line per problem, "error: file:line:col: key: message".
ergopark_cli_test(check_unknown_key "-DARGS=check|${ERGOPARK_BAD}/unknown_key.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: .*unknown_key.yaml:8:5: suburbs\\[0\\]\\.capacty: unknown key \\(did you mean 'capacity'\\?\\)")
ergopark_cli_test(check_missing_key "-DARGS=check|${ERGOPARK_BAD}/missing_key.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=missing_key.yaml:[0-9]+:[0-9]+: classes\\[0\\]\\.count: missing \\(required\\)")
ergopark_cli_test(check_wrong_type "-DARGS=check|${ERGOPARK_BAD}/wrong_type.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=wrong_type.yaml:6:[0-9]+: suburbs\\[0\\]\\.reference: expected a number, found 'lots'")
ergopark_cli_test(check_out_of_range "-DARGS=check|${ERGOPARK_BAD}/out_of_range.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=out_of_range.yaml:11:[0-9]+: classes\\[0\\]\\.count: expected 1 to 1000000 drivers, found 0")
ergopark_cli_test(check_unstable "-DARGS=check|${ERGOPARK_BAD}/unstable.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=unstable.yaml:7:[0-9]+: suburbs\\[0\\]\\.controller: expected a stable system")
ergopark_cli_test(check_three_mistakes "-DARGS=check|${ERGOPARK_BAD}/three_mistakes.yaml" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=3 "-DSTDERR_REGEX=three_mistakes.yaml:6:16: .*three_mistakes.yaml:8:34: .*three_mistakes.yaml:11:12: ")
ergopark_cli_test(check_missing_file "-DARGS=check|${ERGOPARK_BAD}/no_such_file.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=cannot read the scenario file")

set(ensemble_out "${ERGOPARK_CLI_OUT}/ensemble")
ergopark_cli_test(ensemble
                  "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${ensemble_out}|--runs|20|--steps|30|--threads|2|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${ensemble_out}"
                  "-DEXPECT_FILES=${ensemble_out}/stats.csv|${ensemble_out}/summary.json"
                  "-DFIRST_LINE=${ensemble_out}/stats.csv=step,signal,mean,std,min,max"
                  # 30 steps x 15 signals (2 incentives, 2 errors, 3 occupancies, 2 x 3 choices, 2 swings) + the header
                  "-DFILE_LINES=${ensemble_out}/stats.csv=451"
                  "-DFILE_REGEX=${ensemble_out}/summary.json=\"runs\": 20,.*\"signals\": \\{.*\"occupancy.suburb1\": \\{")

# Bad input must fail before anything is created.
set(bad_out "${ERGOPARK_CLI_OUT}/bad_scenario")
ergopark_cli_test(ensemble_bad_scenario
                  "-DARGS=ensemble|${ERGOPARK_BAD}/wrong_type.yaml|--out|${bad_out}|--runs|2|--steps|3|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DREMOVE_FIRST=${bad_out}" "-DEXPECT_ABSENT=${bad_out}")
set(zero_out "${ERGOPARK_CLI_OUT}/zero_runs")
ergopark_cli_test(ensemble_zero_runs
                  "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${zero_out}|--runs|0|--steps|3|--quiet"
                  -DEXPECT_EXIT=2 "-DSTDERR_REGEX=--runs: expected 1 to 1000000000 runs, found 0" "-DREMOVE_FIRST=${zero_out}"
                  "-DEXPECT_ABSENT=${zero_out}")

set(probabilities_out "${ERGOPARK_CLI_OUT}/probabilities/p.csv")
ergopark_cli_test(probabilities
                  "-DARGS=probabilities|${ERGOPARK_PAPER}|--out|${probabilities_out}|--points|3|--max-incentive|10"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${probabilities_out}"
                  "-DFIRST_LINE=${probabilities_out}=class,incentive.suburb1,incentive.suburb2,p.suburb1,p.suburb2,p.city"
                  # 2 classes x 3 x 3 grid points + the header
                  "-DFILE_LINES=${probabilities_out}=19")

# diagnose (reduced: 200 runs x 400 steps per start, a long run of 20000 steps; fixed seed). The paper's
# gains converge in distribution (Theorem 1) to a herding law, ~9.7x the binomial floor (good below 1.5x,
# herding above 3x); gentle ones (tests/data/gentle.yaml) stay within 1.3x of the floor (measured 1.1x
# for seeds 1-6). SUMO scenarios and bad arguments fail before anything is created.
set(diagnose_args "--runs|200|--steps|400|--long-steps|20000|--seed|1|--threads|2|--quiet")
set(diagnose_out "${ERGOPARK_CLI_OUT}/diagnose")
ergopark_cli_test(diagnose_paper_herds "-DARGS=diagnose|${ERGOPARK_PAPER}|--out|${diagnose_out}/paper|${diagnose_args}"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${diagnose_out}/paper"
                  "-DSTDOUT_REGEX=verdict: converges \\(initial conditions forgotten by step [0-9]+\\); stationary spread ([3-9]|[1-9][0-9])\\.[0-9]x the binomial floor \\(suburb[12]\\): herding"
                  "-DFILE_REGEX=${diagnose_out}/paper/diagnose.json=\"converges\": true,.*\"design\": \"herding\"")
ergopark_cli_test(diagnose_gentle_good
                  "-DARGS=diagnose|${PROJECT_SOURCE_DIR}/tests/data/gentle.yaml|--out|${diagnose_out}/gentle|${diagnose_args}"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${diagnose_out}/gentle"
                  "-DSTDOUT_REGEX=verdict: converges \\(initial conditions forgotten by step [0-9]+\\); stationary spread 1\\.[0-2]x the binomial floor \\(suburb[12]\\): good; mean occupancies within the floor"
                  "-DFILE_REGEX=${diagnose_out}/gentle/diagnose.json=\"design\": \"good\"")
# The other verdicts, each from a scenario made to give it (tests/data/diagnose_*.yaml say why): gains
# 2.7x the tuned ones over-correct (2.2x the floor for seeds 1-6: amplified, between 1.5x and 3x); a loop
# too slow to leave its zero start within 400 steps fools the distances of (b) (a mixing step is found)
# but not the averages of (a); an unstable controller's incentive overflows in the long run.
ergopark_cli_test(diagnose_amplified
                  "-DARGS=diagnose|${PROJECT_SOURCE_DIR}/tests/data/diagnose_amplified.yaml|--out|${diagnose_out}/amplified|${diagnose_args}"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${diagnose_out}/amplified"
                  "-DSTDOUT_REGEX=verdict: converges \\(initial conditions forgotten by step [0-9]+\\); stationary spread (1\\.[6-9]|2\\.[0-9])x the binomial floor \\(suburb[12]\\): amplified; mean occupancies within the floor"
                  "-DFILE_REGEX=${diagnose_out}/amplified/diagnose.json=\"converges\": true,.*\"design\": \"amplified\",[^\"]*\"worst_ratio\": (1\\.[6-9]|2\\.[0-9])")
ergopark_cli_test(diagnose_slow_does_not_converge
                  "-DARGS=diagnose|${PROJECT_SOURCE_DIR}/tests/data/diagnose_slow.yaml|--out|${diagnose_out}/slow|${diagnose_args}"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${diagnose_out}/slow"
                  "-DSTDOUT_REGEX=verdict: does NOT converge within 400 steps \\(late ensemble averages differ from the long run's: [a-z0-9.]+ by [0-9.]+ SE; try more --steps\\)"
                  "-DFILE_REGEX=${diagnose_out}/slow/diagnose.json=\"converges\": false,.*\"mixing_step\": [0-9]+,.*\"averages_agree\": false,")
ergopark_cli_test(diagnose_unstable_diverges
                  "-DARGS=diagnose|${PROJECT_SOURCE_DIR}/tests/data/diagnose_unstable.yaml|--out|${diagnose_out}/unstable|${diagnose_args}"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${diagnose_out}/unstable"
                  "-DSTDOUT_REGEX=verdict: diverges: incentive\\.suburb1 is no longer finite from step [0-9]+ of the long run \\(an unstable controller or filter\\); no stationary distribution"
                  "-DFILE_REGEX=${diagnose_out}/unstable/diagnose.json=\"converges\": false,[^{]*\"diverged\": {[^}]*\"signal\": \"incentive\\.suburb1\",[^}]*\"step\": [0-9]+[^}]*},.*\"design\": \"unstable\"")
ergopark_cli_test(diagnose_sumo_refused
                  "-DARGS=diagnose|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${diagnose_out}/sumo|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=plant.type: diagnose needs an abstract plant"
                  "-DREMOVE_FIRST=${diagnose_out}/sumo" "-DEXPECT_ABSENT=${diagnose_out}/sumo")
ergopark_cli_test(diagnose_short_long_run
                  "-DARGS=diagnose|${ERGOPARK_PAPER}|--out|${diagnose_out}/short|--steps|400|--long-steps|1000"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--long-steps: expected at least --steps \\+ 1000 = 1400"
                  "-DREMOVE_FIRST=${diagnose_out}/short" "-DEXPECT_ABSENT=${diagnose_out}/short")

# compare ranks the policies of a scenario with events on common random numbers: after the fare rise the
# tuned feedback leads, the fixed incentive set for the old conditions trails it, none comes last.
set(compare_out "${ERGOPARK_CLI_OUT}/compare_events")
ergopark_cli_test(compare_policies_events
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${compare_out}|--runs|64|--steps|500|--from-step|350|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${compare_out}"
                  "-DEXPECT_FILES=${compare_out}/none/stats.csv|${compare_out}/controlled/stats.csv|${compare_out}/fixed/stats.csv|${compare_out}/band/stats.csv|${compare_out}/comparison.csv|${compare_out}/comparison.json|${compare_out}/runs.csv"
                  "-DFILE_REGEX=${compare_out}/comparison.md=Steps 350..499 of 64 runs.*events at steps 300.*\\| controlled \\| [0-9.]+ \\[[0-9.]+, [0-9.]+\\] \\| top \\|.*\\| band \\|.*\\| fixed \\|.*\\| none \\|.*lead over every other policy is more than noise.*## Runs needed")
set_tests_properties(cli.compare_policies_events PROPERTIES FIXTURES_SETUP compare_events)
# Every interval of that comparison, recomputed independently (SciPy) from its runs.csv.
add_test(NAME cli.compare_intervals_recomputed
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/recompute_intervals.py" "${compare_out}")
set_tests_properties(cli.compare_intervals_recomputed PROPERTIES LABELS cli FIXTURES_REQUIRED compare_events
                     PASS_REGULAR_EXPRESSION "[0-9]+ values checked, 0 disagree")
# One run gives no interval, and the table says so instead of "+- 0".
ergopark_cli_test(compare_one_run
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/compare_one|--runs|1|--steps|40|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${ERGOPARK_CLI_OUT}/compare_one"
                  "-DFILE_REGEX=${ERGOPARK_CLI_OUT}/compare_one/comparison.md=One run: no interval can be given.*One run gives no spread to plan from")
# Kim and Nelson's selection: the tuned feedback, with its guarantee, in fewer runs than the fixed design.
ergopark_cli_test(compare_select_best
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/compare_select|--steps|500|--from-step|350|--select-best|--delta|0.2|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${ERGOPARK_CLI_OUT}/compare_select"
                  "-DFILE_REGEX=${ERGOPARK_CLI_OUT}/compare_select/comparison.json=\"selected\": \"controlled\""
                  "-DSTDERR_REGEX=comparison of 4 policies")
ergopark_cli_test(compare_select_needs_delta
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/compare_nodelta|--select-best|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--delta: --select-best needs the indifference zone"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/compare_nodelta")
ergopark_cli_test(compare_bad_precision
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/compare_badp|--precision|five|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--precision: expected a relative half-width such as 5%"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/compare_badp")
ergopark_cli_test(compare_unknown_metric
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/compare_badm|--precision|5%|--metrics|speed|--steps|20|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--metrics: no metric 'speed'. expected one of"
                  "-DREMOVE_FIRST=${ERGOPARK_CLI_OUT}/compare_badm" "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/compare_badm")
ergopark_cli_test(compare_unknown_policy
                  "-DARGS=compare|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/compare_bad|--policies|fixed,magic|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--policy: expected one of the scenario's policies \\(controlled, none, fixed, band\\), found 'magic'"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/compare_bad")
# --policy band runs the band rule (band 0.1, step 0.05 from pi* = 5.1026): after step 0 each run's
# suburb-1 incentive has moved by exactly one step, down or up (the 8 runs do both: a spread, min pi* - 0.05,
# max pi* + 0.05, where the fixed incentive has none), and at step 19 every run is still within 0.1 of pi*
# (the band pulls back: a rule moving the wrong way drifts 0.05 a step).
ergopark_cli_test(ensemble_policy
                  "-DARGS=ensemble|${PROJECT_SOURCE_DIR}/tests/data/fare_rise.yaml|--out|${ERGOPARK_CLI_OUT}/ensemble_band|--policy|band|--runs|8|--steps|20|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${ERGOPARK_CLI_OUT}/ensemble_band"
                  "-DFILE_REGEX=${ERGOPARK_CLI_OUT}/ensemble_band/stats.csv=[^0-9]1,incentive\\.suburb1,[0-9.]+,0\\.0[0-9]+,5\\.05259[0-9]*,5\\.15259[0-9]*[^0-9.].*[^0-9]19,incentive\\.suburb1,5\\.[01][0-9]*,[0-9.e-]+,5\\.[01][0-9]*,5\\.[01][0-9]*[^0-9.]")

# Wording: an error names the option typed (--days, not --steps), counts take their noun's number, and
# tune refuses too few probing days before it says it is identifying anything.
ergopark_cli_test(run_days_zero "-DARGS=run|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${ERGOPARK_CLI_OUT}/days_zero|--days|0"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--days: expected 1 to 100000 days, found 0"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/days_zero")
ergopark_cli_test(check_one_suburb "-DARGS=check|${PROJECT_SOURCE_DIR}/tests/data/diagnose_unstable.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=100 drivers in 2 classes, 1 suburb and the city")
ergopark_cli_test(tune_identify_too_few "-DARGS=tune|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${tune_bad}|--identify|2"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--identify: expected at least 4 probing days for 2 suburbs"
                  "-DEXPECT_ABSENT=${tune_bad}")
# Four probing days for two suburbs fit, with one spare day: tune warns that the fit can hardly be trusted.
ergopark_cli_test(tune_identify_few "-DARGS=tune|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${ERGOPARK_CLI_OUT}/tune_few/small.yaml|--identify|4"
                  -DEXPECT_EXIT=0 "-DSTDERR_REGEX=--identify 4: the fit of 2 suburbs keeps only 1 day spare; 6 days or more")
set_tests_properties(cli.tune_identify_few PROPERTIES LABELS "cli;sumo")

# Counts and seeds are range-checked before anything is created: a negative number (which CLI11 would
# read into an unsigned as 2^64-1), an overflowing one, a fraction, a count beyond what a machine holds.
set(count_out "${ERGOPARK_CLI_OUT}/bad_count")
foreach(bad IN ITEMS "--runs|-1" "--runs|18446744073709551616" "--steps|-1" "--steps|1000000000000" "--seed|-1"
                     "--seed|18446744073709551616" "--seed|1.5" "--threads|0" "--threads|-2" "--workers|0"
                     "--workers|99999999999999999999" "--days|+3" "--runs|1e3")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  ergopark_cli_test(ensemble_bad_count${id}
                    "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${count_out}|--runs|2|--steps|3|--quiet|${bad}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=^error: command line: --(runs|steps|days|seed|threads|workers): expected"
                    "-DREMOVE_FIRST=${count_out}" "-DEXPECT_ABSENT=${count_out}")
endforeach()
foreach(bad IN ITEMS "--runs|-1" "--seed|-1" "--steps|0")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  ergopark_cli_test(compare_bad_count${id}
                    "-DARGS=compare|${ERGOPARK_PAPER}|--out|${count_out}|--quiet|${bad}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=command line: --(runs|steps|seed): expected"
                    "-DREMOVE_FIRST=${count_out}" "-DEXPECT_ABSENT=${count_out}")
endforeach()
set(prob_bad "${ERGOPARK_CLI_OUT}/bad_probabilities/p.csv")
foreach(bad IN ITEMS "--points|-1" "--points|1" "--points|99999999999" "--max-incentive|-1" "--max-incentive|nan"
                     "--max-incentive|inf" "--max-incentive|0")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  ergopark_cli_test(probabilities_bad${id} "-DARGS=probabilities|${ERGOPARK_PAPER}|--out|${prob_bad}|${bad}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=command line: --(points|max-incentive): expected"
                    "-DREMOVE_FIRST=${prob_bad}" "-DEXPECT_ABSENT=${prob_bad}")
endforeach()

# --connect is HOST:PORT, refused at the door (not a "send failed" after SUMO was started).
foreach(bad IN ITEMS "nonsense" "host:0" "host:65536" ":8813" "host:88x")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  ergopark_cli_test(run_bad_connect_${id}
                    "-DARGS=run|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${count_out}|--connect|${bad}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--connect: expected HOST:PORT"
                    "-DREMOVE_FIRST=${count_out}" "-DEXPECT_ABSENT=${count_out}")
endforeach()

# A non-empty --out (an earlier result) is refused, so no stale file sits beside the new ones; with
# --overwrite it is replaced wholly (the planted file is gone).
set(used_out "${ERGOPARK_CLI_OUT}/used")
ergopark_cli_test(ensemble_non_empty_out "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${used_out}|--runs|2|--steps|3|--quiet"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--out: .*used: is not empty" "-DREMOVE_FIRST=${used_out}"
                  "-DWRITE_FIRST=${used_out}/trace.csv=stale" "-DFILE_REGEX=${used_out}/trace.csv=stale")
set(replaced_out "${ERGOPARK_CLI_OUT}/replaced")
ergopark_cli_test(ensemble_overwrite "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${replaced_out}|--runs|2|--steps|3|--quiet|--overwrite"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${replaced_out}" "-DWRITE_FIRST=${replaced_out}/trace.csv=stale"
                  "-DEXPECT_FILES=${replaced_out}/stats.csv" "-DEXPECT_ABSENT=${replaced_out}/trace.csv")
ergopark_cli_test(ensemble_overwrite_refuses_cwd "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|.|--runs|2|--steps|3|--overwrite"
                  "-DWORKING_DIR=${CMAKE_CURRENT_BINARY_DIR}" -DEXPECT_EXIT=2 "-DSTDERR_REGEX=--overwrite would remove it")

# With stderr not a terminal (here a pipe), progress is logged as lines of its own, the last one at the end.
set(progress_out "${ERGOPARK_CLI_OUT}/progress")
ergopark_cli_test(ensemble_progress_lines "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${progress_out}|--runs|2|--steps|3"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${progress_out}" "-DSTDERR_REGEX=progress: 6/6 steps, ")

# `ergopark network`: a folder from an existing SUMO scenario (the small network's own net and parking file,
# its layout left behind) and from an OSM extract (tests/data/osm/town.osm.xml, a made-up town: netconvert,
# polyconvert for its amenity=parking lots, ptlines2flows.py for its bus line); `check` passes on a scenario
# naming each folder, and one day runs on it (label sumo: SUMO simulates), on the town with persons who walk
# on its car-only net and ride its buses. Bad locations: one line naming the option and the ID, nothing written.
set(built "${ERGOPARK_CLI_OUT}/network")
set(small_net "${PROJECT_SOURCE_DIR}/networks/small")
set(small_source "--net|${small_net}/small.net.xml|--additional|${small_net}/parking.add.xml")
foreach(case IN ITEMS sumo osm)
  if(case STREQUAL "sumo")
    set(BUILT_NETWORK small_built)
    set(SUBURB1 suburb1)
    set(SUBURB2 suburb2)
    set(source "${small_source}")
    set(locations "--city|pa_cbd_0,pa_cbd_1,pa_cbd_2,pa_cbd_3,pa_cbd_4,pa_cbd_5|--suburb|suburb1=pa_s1|--suburb|suburb2=pa_s2")
    set(summary "8 parking areas in 3 locations \\(city 150, suburb1 250, suburb2 250 spaces\\), 24 homes, [0-9]+ CBD edges, 0 unreachable")
    # The source has no buses: a shuttle is generated from each suburb's lot to the City, and its
    # persons ride it (its chargingStations are the source's own, kept).
    set(layout_regex "\"routes\": \\[[^]a-z]*\"shuttles.rou.xml\"[^]a-z]*\\],.*\"charging_stations\": {[^a-z0-9_\"]*\"suburb1\": [^a-z0-9_\"]*\"cs_s1\".*\"bus_stops\": {[^a-z]*\"city\": \\[[^]a-z]*\"bs_shuttle_city\"[^]a-z]*\\],[^a-z]*\"suburb1\": \\[[^]a-z]*\"bs_shuttle_suburb1\"[^]a-z]*\\],[^a-z]*\"suburb2\": \\[[^]a-z]*\"bs_shuttle_suburb2\"[^]a-z]*\\][^a-z]*},[^a-z]*\"bus_lines\": \\[[^]a-z]*\"shuttle_suburb1\",[^]a-z]*\"shuttle_suburb2\"[^]a-z]*\\]")
    set(PERSONS true)
    set(pt_files "|${built}/${BUILT_NETWORK}/shuttle_stops.add.xml|${built}/${BUILT_NETWORK}/shuttles.rou.xml")
    set(day_regex "metric.bus_load_max,[1-9][0-9]*,.*metric.persons_not_arrived,0,.*metric.energy_charged_kwh,[1-9]")
  else()
    set(BUILT_NETWORK town_built)
    set(SUBURB1 west)
    set(SUBURB2 east)
    set(source "--osm|${PROJECT_SOURCE_DIR}/tests/data/osm/town.osm.xml")
    set(locations "--city|201,301|--suburb|west=202|--suburb|east=203|--homes|6")
    set(summary "4 parking areas in 3 locations \\(city 55, west 332, east 120 spaces\\), 6 homes, [0-9]+ CBD edges, 0 unreachable")
    # OSM tags no chargers here: the default one per suburb lot, none in the City; each location has the stop
    # of its own direction and the other's (both within 500 m), the bus line one flow per direction.
    set(layout_regex "\"routes\": \\[[^]a-z]*\"buses.rou.xml\"[^]a-z]*\\],.*\"charging_stations\": {[^a-z0-9_\"]*\"west\": [^a-z0-9_\"]*\"cs_202\"[^a-z0-9_\"]*\"east\": [^a-z0-9_\"]*\"cs_203\"[^a-z0-9_\"]*}.*\"bus_stops\": {[^a-z]*\"city\": \\[[^]a-z]*\"-42\",[^]a-z]*\"42\"[^]a-z]*\\],[^a-z]*\"west\": \\[[^]a-z]*\"41\",[^]a-z]*\"-41\"[^]a-z]*\\],[^a-z]*\"east\": \\[[^]a-z]*\"43\",[^]a-z]*\"-43\"[^]a-z]*\\][^a-z]*},[^a-z]*\"bus_lines\": \\[[^]a-z]*\"1:0\",[^]a-z]*\"1:1\"[^]a-z]*\\]")
    set(PERSONS true)
    set(pt_files "|${built}/${BUILT_NETWORK}/bus_stops.add.xml|${built}/${BUILT_NETWORK}/buses.rou.xml")
    # every person arrives, and some rode a bus (the west and east lots are 0.8-1.3 km from the City's edges)
    set(day_regex "metric.bus_load_max,[1-9][0-9]*,.*metric.persons_not_arrived,0,")
  endif()
  set(folder "${built}/${BUILT_NETWORK}")
  configure_file("${PROJECT_SOURCE_DIR}/tests/data/built_network.yaml.in" "${built}/${BUILT_NETWORK}.yaml" @ONLY)
  ergopark_cli_test(network_from_${case} "-DARGS=network|${source}|${locations}|--out|${folder}|--overwrite"
                    -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=${summary}"
                    "-DEXPECT_FILES=${folder}/${BUILT_NETWORK}.net.xml|${folder}/parking.add.xml|${folder}/rerouters.add.xml|${folder}/vtypes.add.xml|${folder}/layout.json|${folder}/report.md${pt_files}"
                    "-DFILE_REGEX=${folder}/layout.json=${layout_regex}")
  set_tests_properties(cli.network_from_${case} PROPERTIES FIXTURES_SETUP built_${case})
  # Homes are never where commuters drive to: a CBD edge or a lot's edge.
  add_test(NAME cli.network_homes_outside_${case}
           COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/homes_outside.py" "${folder}")
  set_tests_properties(cli.network_homes_outside_${case} PROPERTIES FIXTURES_REQUIRED built_${case} LABELS "cli;sumo")
  ergopark_cli_test(check_built_${case} "-DARGS=check|${built}/${BUILT_NETWORK}.yaml" -DEXPECT_EXIT=0
                    "-DSTDOUT_REGEX=is valid: 150 drivers in 2 classes, 2 suburbs")
  set_tests_properties(cli.check_built_${case} PROPERTIES FIXTURES_REQUIRED built_${case})
  set(day_out "${built}/${BUILT_NETWORK}_run")
  ergopark_cli_test(run_built_${case} "-DARGS=run|${built}/${BUILT_NETWORK}.yaml|--out|${day_out}|--days|1|--quiet|--overwrite"
                    -DEXPECT_EXIT=0 "-DFILE_REGEX=${day_out}/stats.csv=${day_regex}")
  set_tests_properties(cli.run_built_${case} PROPERTIES FIXTURES_REQUIRED built_${case} LABELS "cli;sumo")
endforeach()
# Homes and CBD from the TAZs small's own builder writes: its 24 home edges and 48 CBD edges, exactly.
ergopark_cli_test(network_from_taz "-DARGS=network|${small_source}|--city|pa_cbd_0,pa_cbd_1|--suburb|s1=pa_s1|--taz|${small_net}/districts.taz.xml|--home-taz|homes|--cbd-taz|cbd|--out|${built}/taz|--overwrite"
                  -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=3 parking areas in 2 locations \\(city 50, s1 250 spaces\\), 24 homes, 48 CBD edges, 0 unreachable"
                  "-DFILE_REGEX=${built}/taz/layout.json=\"origins\": \\[[^]]*\"hwb_hwa\",[^]]*\"hsc_hse\"")
# Homes and CBD from polygons in the net's coordinates (town's west entry road both ways; the main street's
# middle four edges); a point with a negative coordinate needs the --option=... form.
set(town_polygons "${built}/town_polygons")
ergopark_cli_test(network_from_polygons "-DARGS=network|--osm|${PROJECT_SOURCE_DIR}/tests/data/osm/town.osm.xml|--city|201,301|--suburb|west=202|--suburb|east=203|--home-polygon=-10,1000 760,1000 760,1200 -10,1200|--cbd-polygon|700,1000|2300,1000|2300,1200|700,1200|--out|${town_polygons}|--overwrite"
                  -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=2 homes, 4 CBD edges, 0 unreachable"
                  "-DFILE_REGEX=${town_polygons}/layout.json=\"origins\": \\[[^]\"]*\"-100#0\",[^]\"]*\"100#0\"[^]\"]*\\],[^]\"]*\"cbd_edges\": \\[[^]\"]*\"-100#1\",[^]\"]*\"-106#0\",[^]\"]*\"100#1\",[^]\"]*\"106#0\"[^]\"]*\\]")
set_tests_properties(cli.network_from_polygons PROPERTIES FIXTURES_SETUP built_polygons)
set(BUILT_NETWORK town_polygons)
set(PERSONS false)
set(SUBURB1 west)
set(SUBURB2 east)
configure_file("${PROJECT_SOURCE_DIR}/tests/data/built_network.yaml.in" "${built}/town_polygons.yaml" @ONLY)
ergopark_cli_test(check_built_polygons "-DARGS=check|${built}/town_polygons.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=is valid: 150 drivers in 2 classes, 2 suburbs")
set_tests_properties(cli.check_built_polygons PROPERTIES FIXTURES_REQUIRED built_polygons)
# An extract with stop positions but no route relation (the town without its bus line): netconvert makes no
# busStops of them; without the shuttle (--shuttle-period 0) the folder has no buses (routes: []), and the
# report says so.
file(READ "${PROJECT_SOURCE_DIR}/tests/data/osm/town.osm.xml" town_osm)
string(REGEX REPLACE "  <relation .*</relation>\n" "" town_osm "${town_osm}")
file(WRITE "${built}/town_without_buses.osm.xml" "${town_osm}")
set(town_no_buses "${built}/town_no_buses")
ergopark_cli_test(network_from_osm_without_buses "-DARGS=network|--osm|${built}/town_without_buses.osm.xml|--city|201,301|--suburb|west=202|--suburb|east=203|--homes|6|--shuttle-period|0|--out|${town_no_buses}|--overwrite"
                  -DEXPECT_EXIT=0 "-DEXPECT_ABSENT=${town_no_buses}/bu*|${town_no_buses}/shuttle*"
                  "-DFILE_REGEX=${town_no_buses}/report.md=Public transport: netconvert found 0 busStops and 0 bus ptLines in the extract, no bus line with two stops: no buses")
# A SUMO net whose parking file has no chargingStations: one over each suburb lot (reported), so electric
# cars charge; with --charging-kw 0 --shuttle-period 0 neither chargers nor buses, and a comparison there
# names what this network cannot measure instead of showing 0 (energy charged, the buses' metrics).
file(READ "${small_net}/parking.add.xml" small_parking)
string(REGEX REPLACE "    <chargingStation [^\n]*\n" "" small_parking "${small_parking}")
file(WRITE "${built}/no_chargers/parking.add.xml" "${small_parking}")
set(no_chargers "--net|${small_net}/small.net.xml|--additional|${built}/no_chargers/parking.add.xml|--city|pa_cbd_0,pa_cbd_1|--suburb|suburb1=pa_s1|--suburb|suburb2=pa_s2|--homes|6")
ergopark_cli_test(network_adds_chargers "-DARGS=network|${no_chargers}|--out|${built}/chargers_added|--overwrite"
                  -DEXPECT_EXIT=0 "-DFILE_REGEX=${built}/chargers_added/layout.json=\"charging_stations\": {[^a-z0-9_\"]*\"suburb1\": [^a-z0-9_\"]*\"cs_pa_s1\"[^a-z0-9_\"]*\"suburb2\": [^a-z0-9_\"]*\"cs_pa_s2\""
                  "-DFILE_REGEX=${built}/chargers_added/report.md=charging: one 22 kW chargingStation over each of 2 suburb lots without one in the source")
set_tests_properties(cli.network_adds_chargers PROPERTIES LABELS "cli;sumo")
set(BUILT_NETWORK bare)
set(SUBURB1 suburb1)
set(SUBURB2 suburb2)
set(PERSONS true)
configure_file("${PROJECT_SOURCE_DIR}/tests/data/built_network.yaml.in" "${built}/bare.yaml" @ONLY)
ergopark_cli_test(network_bare "-DARGS=network|${no_chargers}|--charging-kw|0|--shuttle-period|0|--out|${built}/bare|--overwrite"
                  -DEXPECT_EXIT=0 "-DEXPECT_ABSENT=${built}/bare/bu*|${built}/bare/shuttle*"
                  "-DFILE_REGEX=${built}/bare/report.md=charging: none \\(--charging-kw 0\\): energy charged is not measured on this net")
set_tests_properties(cli.network_bare PROPERTIES LABELS "cli;sumo" FIXTURES_SETUP built_bare)
ergopark_cli_test(compare_bare "-DARGS=compare|${built}/bare.yaml|--out|${built}/bare_compare|--runs|1|--days|1|--quiet|--overwrite"
                  -DEXPECT_EXIT=0
                  "-DFILE_REGEX=${built}/bare_compare/comparison.md=Not measured by this plant, so left out \\(0 in stats.csv\\): [^.]*wait_min, bus_ride_min, bus_load_max, bus_load_mean, denied_boardings, energy_charged_kwh")
set_tests_properties(cli.compare_bare PROPERTIES LABELS "cli;sumo" FIXTURES_REQUIRED built_bare)
# A starting scenario with the folder (--scenario-out): utilities from the net, tuned controllers; check
# passes with no warning (no class all-or-nothing), and a day runs on it with persons riding the shuttles.
set(start "${built}/start.yaml")
ergopark_cli_test(network_scenario_out "-DARGS=network|${small_source}|--city|pa_cbd_0,pa_cbd_1,pa_cbd_2,pa_cbd_3,pa_cbd_4,pa_cbd_5|--suburb|suburb1=pa_s1|--suburb|suburb2=pa_s2|--out|${built}/start|--overwrite|--scenario-out|${start}"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${start}"
                  "-DSTDOUT_REGEX=start.yaml: a starting scenario on it@@Controllers designed by `ergopark tune`"
                  "-DFILE_REGEX=${start}=# At no incentive the logit expects city [0-9]+, suburb1 [0-9]+, suburb2 [0-9]+.*currency: EUR.*network: start\n.*designed by ergopark tune.*city: {car_min: [0-9.]+, walk_min: [0-9.]+, wait_min: 0, bus_min: 0, fare: 4")
set_tests_properties(cli.network_scenario_out PROPERTIES LABELS "cli;sumo" FIXTURES_SETUP built_start)
ergopark_cli_test(check_scenario_out "-DARGS=check|${start}" -DEXPECT_EXIT=0 -DSTDERR_LINES=0
                  "-DSTDOUT_REGEX=is valid: 455 drivers in 2 classes, 2 suburbs@@Linearised closed loop: stable")
set_tests_properties(cli.check_scenario_out PROPERTIES FIXTURES_REQUIRED built_start)
ergopark_cli_test(run_scenario_out "-DARGS=run|${start}|--out|${built}/start_run|--days|1|--quiet|--overwrite"
                  -DEXPECT_EXIT=0 "-DFILE_REGEX=${built}/start_run/stats.csv=metric.bus_load_max,[1-9][0-9]*,.*metric.persons_not_arrived,0,")
set_tests_properties(cli.run_scenario_out PROPERTIES LABELS "cli;sumo" FIXTURES_REQUIRED built_start)
# SUMO itself failing (a net it cannot parse): SUMO's own error in its words on one line, and where the log
# with the day's options is kept (beside the day's outputs); exit 1 (a failure while running, not bad input).
set(broken_sumo "${ERGOPARK_CLI_OUT}/broken_sumo")
file(COPY "${small_net}" "${PROJECT_SOURCE_DIR}/networks/vtypes.add.xml" DESTINATION "${broken_sumo}")
file(READ "${small_net}/small.net.xml" small_net_text)
string(REPLACE "<edge " "<broken\n<edge " small_net_text "${small_net_text}")
file(WRITE "${broken_sumo}/small/small.net.xml" "${small_net_text}")
file(READ "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" small_yaml)
string(REPLACE "network: ../networks/small" "network: small" small_yaml "${small_yaml}")
file(WRITE "${broken_sumo}/broken.yaml" "${small_yaml}")
ergopark_cli_test(run_sumo_error "-DARGS=run|${broken_sumo}/broken.yaml|--out|${broken_sumo}/run|--days|1|--overwrite"
                  -DEXPECT_EXIT=1
                  "-DFILE_REGEX=${broken_sumo}/run/sumo/run0/day0/sumo_messages.log=^sumo -n [^\n]*small.net.xml.*\nError: "
                  "-DSTDERR_REGEX=\nerror: SUMO start: Error: [^\n]*small.net.xml[^\n]* \\| full log \\(with SUMO's options\\): [^\n]*/run/sumo/run0/day0/sumo_messages.log\n$")
set_tests_properties(cli.run_sumo_error PROPERTIES LABELS "cli;sumo")
# An extract as a download cuts it: a parking way and a landuse way whose nodes lie outside the bounding box.
# They are dropped and counted in the report, not fatal (polyconvert alone quits on the first).
file(READ "${PROJECT_SOURCE_DIR}/tests/data/osm/town.osm.xml" town_osm)
string(REPLACE "  <way id=\"201\"" "  <way id=\"299\"><nd ref=\"999001\"/><nd ref=\"999002\"/><tag k=\"amenity\" v=\"parking\"/></way>\n  <way id=\"298\"><nd ref=\"999003\"/><tag k=\"landuse\" v=\"residential\"/></way>\n  <way id=\"201\"" town_osm "${town_osm}")
file(WRITE "${built}/town_cut.osm.xml" "${town_osm}")
ergopark_cli_test(network_from_cut_extract "-DARGS=network|--osm|${built}/town_cut.osm.xml|--city|201,301|--suburb|west=202|--suburb|east=203|--homes|6|--out|${built}/town_cut|--overwrite"
                  -DEXPECT_EXIT=0
                  "-DFILE_REGEX=${built}/town_cut/report.md=2 OSM ways without a shape \\(cut by the extract's bounding box: their nodes are outside it\\) were dropped: 298, 299")
set_tests_properties(cli.network_from_cut_extract PROPERTIES LABELS "cli;sumo")
# A build that fails late (the net already copied into its folder) with --overwrite leaves the old folder as it was, and no
# staging folder beside it: the new one replaces it only once it is complete.
set(kept "${built}/kept")
# A SUMO tool that fails says why in SUMO's own words (not only "Quitting (on error)."), the command and
# where its whole log is; nothing is left in --out.
ergopark_cli_test(network_tool_failure "-DARGS=network|--osm|${ERGOPARK_BAD}/broken.osm.xml|--city|1|--out|${built}/broken"
                  -DEXPECT_EXIT=1 "-DEXPECT_ABSENT=${built}/broken"
                  "-DSTDERR_REGEX=^error: netconvert failed \\(exit 1\\): Error: unterminated end tag 'osm'\n  Quitting \\(on error\\)\\.\n  command: netconvert --osm-files [^ ]*broken.osm.xml .*\n  full log: [^ ]*ergopark-netconvert-[^ ]*\\.log")
set_tests_properties(cli.network_tool_failure PROPERTIES LABELS "cli;sumo")
# A net written by a newer SUMO (1.20, with vehicle classes 1.15 refuses): the folder gets a copy fitted to
# this SUMO, the report says what was removed, and the user's file is left as it was.
file(READ "${small_net}/small.net.xml" newer_net)
string(REGEX REPLACE "<net version=\"[0-9.]+\"" "<net version=\"1.20\"" newer_net "${newer_net}")
string(REGEX REPLACE "(<lane id=\"[^\"]*\" index=\"0\") speed" "\\1 disallow=\"container cable_car\" speed" newer_net "${newer_net}")
file(WRITE "${built}/newer/small.net.xml" "${newer_net}")
ergopark_cli_test(network_from_newer_sumo "-DARGS=network|--net|${built}/newer/small.net.xml|--additional|${small_net}/parking.add.xml|--city|pa_cbd_0,pa_cbd_1|--suburb|s1=pa_s1|--homes|4|--out|${built}/newer_built|--overwrite"
                  -DEXPECT_EXIT=0 "-DSTDERR_REGEX=note: the net was written by SUMO 1.20, newer than this SUMO \\(1.15[.0-9]*\\): vehicle classes SUMO 1.15[.0-9]* does not know removed from the lanes' permissions: cable_car \\([0-9]+ lists\\), container \\([0-9]+ lists\\); `small.net.xml` itself is unchanged"
                  "-DFILE_REGEX=${built}/newer_built/report.md=the net was written by SUMO 1.20")
set_tests_properties(cli.network_from_newer_sumo PROPERTIES LABELS "cli;sumo")
# Areas no home reaches are named, those most homes miss first, with the option that brought the net in.
ergopark_cli_test(network_unreachable_area "-DARGS=network|--net|${ERGOPARK_BAD}/cut_lot/cut.net.xml|--additional|${ERGOPARK_BAD}/cut_lot/parking.add.xml|--city|pa_city|--suburb|s=pa_cut|--cbd-radius|10|--out|${built}/cut"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DEXPECT_ABSENT=${built}/cut"
                  "-DSTDERR_REGEX=^error: --net: no car edge reaches every chosen parking area \\(1 pair unreachable\\): unreachable areas pa_cut \\(from 1 of 1 home tried\\); choose other areas")
set_tests_properties(cli.network_unreachable_area PROPERTIES LABELS "cli;sumo")
ergopark_cli_test(network_to_keep "-DARGS=network|${small_source}|--city|pa_cbd_0|--suburb|s1=pa_s1|--homes|2|--out|${kept}|--overwrite"
                  -DEXPECT_EXIT=0 "-DFILE_REGEX=${kept}/layout.json=\"origins\"")
set_tests_properties(cli.network_to_keep PROPERTIES FIXTURES_SETUP kept_network)
ergopark_cli_test(network_failed_overwrite "-DARGS=network|${small_source}|--city|pa_cbd_0|--suburb|s1=pa_s1|--cbd-edges|nope|--out|${kept}|--overwrite"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=^error: --cbd-edges: edge 'nope' is not in the net"
                  "-DFILE_REGEX=${kept}/layout.json=\"cbd_edges\": \\[[^]]*\"cA0_cA1\"" "-DEXPECT_ABSENT=${built}/.kept.*")
set_tests_properties(cli.network_failed_overwrite PROPERTIES FIXTURES_REQUIRED kept_network)
set(bad_network "${built}/bad")
foreach(bad IN ITEMS  # name@locations@what stderr says
        "unknown_area@--city|pa_cbd_0,pa_nope|--suburb|s=pa_s1@--city: parking area 'pa_nope' is not defined in parking.add.xml"
        "area_twice@--city|pa_cbd_0|--suburb|s=pa_s1|--suburb|t=pa_s1@--suburb t: parking area 'pa_s1' is already in location s \\(--suburb s=pa_s1\\). an area belongs to one location"
        "place_claimed_twice@--city|polygon:-100,-100 600,-100 600,600 -100,600|--suburb|s=pa_cbd_0@--suburb s: parking area 'pa_cbd_0' is already in location city \\(--city polygon:-100,-100 600,-100 600,600 -100,600\\)"
        "circle_covers_nothing@--city|xy:0,0,3@--city: xy:0,0,3: no parkingArea's middle lies within 3 m of x,y 0,0 \\(net coordinates\\). nearest: pa_cbd_0 98 m away, pa_cbd_3 300 m away, pa_cbd_2 363 m away"
        "polygon_covers_nothing@--city|polygon:1000,1000 1100,1000 1100,1100@--city: no parkingArea's middle lies inside the polygon. nearest: pa_cbd_4 925 m from it, pa_cbd_5 939 m from it"
        "name_matches_nothing@--city|name:markt@--city: name:markt: no parkingArea's name or street name contains 'markt' \\(searched 8 parkingAreas. --list-areas shows their names and streets\\)"
        "latlon_without_projection@--city|latlon:48,11,100@--city: latlon:48,11,100: the net has no geographic projection"
        "circle_without_radius@--city|xy:0,0@--city: expected xy:X,Y,R \\(a point in the net's coordinates and a radius > 0, m\\), found 'xy:0,0'"
        "latlon_out_of_range@--suburb|s=latlon:11,200,50|--city|pa_cbd_0@--suburb s: expected latlon:LAT,LON,R \\(WGS84 degrees, latitude first"
        "empty_name@--city|name:@--city: expected name:TEXT"
        "unknown_place_kind@--city|geo:48,11,100@--city: parking area 'geo:48' is not defined in parking.add.xml \\(8 parkingAreas there. a place is xy:, latlon:, polygon:, name:...\\)"
        "unknown_taz@--city|pa_cbd_0|--taz|${small_net}/districts.taz.xml|--home-taz|nope@--home-taz: TAZ 'nope' is not in .*districts.taz.xml"
        "taz_without_file@--city|pa_cbd_0|--cbd-taz|cbd@--cbd-taz: expected with --taz FILE and without --cbd-edges"
        "polygon_two_points@--city|pa_cbd_0|--home-polygon|1,2|3,4@--home-polygon: expected at least 3 points X,Y enclosing an area, found 2 point.s."
        "polygon_on_a_line@--city|pa_cbd_0|--cbd-polygon|1,1|2,2|3,3@--cbd-polygon: expected at least 3 points X,Y enclosing an area, found 3 point.s. on a line"
        "polygon_not_a_point@--city|pa_cbd_0|--home-polygon|1,2|x,4|5,6@--home-polygon: expected points X,Y in the net's coordinates .m., found 'x,4'"
        "polygon_and_edges@--city|pa_cbd_0|--cbd-edges|e|--cbd-polygon|0,0|1,0|0,1@--cbd-polygon: expected without --cbd-edges"
        "polygon_outside@--city|pa_cbd_0|--home-polygon|90000,0|91000,0|91000,1000@--home-polygon: no car edge lies wholly inside the polygon .the net spans x [-0-9]+..[0-9]+, y [-0-9]+..[0-9]+ m.")
  string(REPLACE "@" ";" parts "${bad}")
  list(GET parts 0 name)
  list(GET parts 1 locations)
  list(GET parts 2 message)
  # A folder per case: ctest runs them side by side, and one's folder must not be seen by another.
  ergopark_cli_test(network_${name} "-DARGS=network|${small_source}|${locations}|--out|${bad_network}_${name}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=^error: ${message}"
                    "-DREMOVE_FIRST=${bad_network}_${name}" "-DEXPECT_ABSENT=${bad_network}_${name}")
endforeach()
# --list-areas: each area's ID, capacity, lane, middle (net x,y; lon,lat where the net has a projection), street
# and lot name, as a table (small: no projection, no names, so no lon,lat columns) or tab-separated; the town's
# Am Rathaus node (lon 11.0250) has its area on Hauptstrasse just south of it. --areas-geojson writes them as
# points (lon/lat, or small's own x,y, said so), one feature a line; each file parses as JSON.
set(listed "${ERGOPARK_CLI_OUT}/listed")
set(town_osm "${PROJECT_SOURCE_DIR}/tests/data/osm/town.osm.xml")
ergopark_cli_test(network_list_areas_small "-DARGS=network|${small_source}|--list-areas" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=^id +capacity +lane +x +y +street +name\npa_cbd_0 +25 +cA0_cA1_0 +4\\.8 +98\\.0 +- +-\n@@\npa_s2 +250 +s2ol0a_s2ol0b_0 +3600\\.0 +551\\.6 +- +-\n8 parkingAreas, 650 spaces. x, y: the area's middle in the net's coordinates \\(m\\). no lon, lat: the net has no geographic projection\n$")
ergopark_cli_test(network_list_areas_osm "-DARGS=network|--osm|${town_osm}|--list-areas" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=^id +capacity +lane +x +y +lon +lat +street +name\n201 +40 +-105#1_0 +1484\\.3 +1335\\.2 +11\\.0199[0-9]+ +48\\.0020[0-9]+ +Querstrasse 5 +Marktplatz\n@@\n301 +15 +-106#0_0 +1864\\.6 +1126\\.0 +11\\.02500[0-9] +48\\.0000[0-9]+ +Hauptstrasse +Am Rathaus\n4 parkingAreas, 507 spaces. .*. lon, lat: WGS84\n$")
set_tests_properties(cli.network_list_areas_osm PROPERTIES LABELS "cli;sumo")
ergopark_cli_test(network_list_areas_tsv_geojson "-DARGS=network|--osm|${town_osm}|--list-areas|--format|tsv|--areas-geojson|${listed}/town.geojson"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${listed}" "-DWRITE_FIRST=${listed}/.keep=folder"
                  "-DSTDOUT_REGEX=^id\tcapacity\tlane\tx\ty\tlon\tlat\tstreet\tname\n201\t40\t-105#1_0\t1484\\.3\t1335\\.2\t11\\.0199[0-9]+\t48\\.0020[0-9]+\tQuerstrasse 5\tMarktplatz\n202\t[^\n]*\tHauptstrasse\tP\\+R West\n203\t[^\n]*\n301\t15\t-106#0_0\t[^\n]*\tHauptstrasse\tAm Rathaus\n$"
                  "-DFILE_REGEX=${listed}/town.geojson=^{\"type\": \"FeatureCollection\", \"coordinate_system\": \"WGS84 lon/lat\", \"features\": \\[\n.*\n{\"type\": \"Feature\", \"id\": \"301\", \"geometry\": {\"type\": \"Point\", \"coordinates\": \\[11\\.025[0-9]*, 48\\.0000[0-9]+\\]}, \"properties\": {\"id\": \"301\", \"capacity\": 15, \"lane\": \"-106#0_0\", \"street\": \"Hauptstrasse\", \"name\": \"Am Rathaus\", \"x\": 1864\\.6[0-9], \"y\": 1125\\.9[0-9]}}\n\\]}\n$")
set_tests_properties(cli.network_list_areas_tsv_geojson PROPERTIES LABELS "cli;sumo" FIXTURES_SETUP geojson_osm)
ergopark_cli_test(network_areas_geojson_small "-DARGS=network|${small_source}|--areas-geojson|${listed}_small.geojson"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${listed}_small.geojson"
                  "-DSTDOUT_REGEX=^[^\n]*listed_small.geojson: 8 parkingAreas as GeoJSON points \\(the net has no projection: its own x,y in m, not lon/lat\\)\n$"
                  "-DFILE_REGEX=${listed}_small.geojson=^{\"type\": \"FeatureCollection\", \"coordinate_system\": \"the net's own x,y in metres, not the WGS84 lon/lat GeoJSON requires: the net has no geographic projection\", \"features\": \\[\n{\"type\": \"Feature\", \"id\": \"pa_cbd_0\", \"geometry\": {\"type\": \"Point\", \"coordinates\": \\[4\\.8, 98\\.0\\]}, \"properties\": {\"id\": \"pa_cbd_0\", \"capacity\": 25, \"lane\": \"cA0_cA1_0\", \"street\": \"\", \"name\": \"\", \"x\": 4\\.8, \"y\": 98\\.0}},\n")
set_tests_properties(cli.network_areas_geojson_small PROPERTIES FIXTURES_SETUP geojson_small)
foreach(case IN ITEMS osm small)
  set(geojson "${listed}/town.geojson")
  if(case STREQUAL "small")
    set(geojson "${listed}_small.geojson")
  endif()
  add_test(NAME cli.network_areas_geojson_parses_${case} COMMAND "${Python3_EXECUTABLE}" -m json.tool "${geojson}")
  set_tests_properties(cli.network_areas_geojson_parses_${case} PROPERTIES FIXTURES_REQUIRED geojson_${case} LABELS cli)
endforeach()
ergopark_cli_test(network_areas_geojson_no_folder "-DARGS=network|${small_source}|--areas-geojson|${listed}_nowhere/a.geojson"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DEXPECT_ABSENT=${listed}_nowhere"
                  "-DSTDERR_REGEX=^error: --areas-geojson: cannot write '[^']*listed_nowhere/a.geojson' \\(its folder does not exist\\)")
# Locations by place select the same areas as network_from_{sumo,osm} by ID, and so build the same folder
# (layout.json byte for byte, in a folder of the same name): small's City as a polygon round its CBD and
# suburb1 as a circle in net coordinates; the town's City as a circle in lat,lon (Marktplatz and Am Rathaus),
# west as a circle in net coordinates, east by its lot's name (P+R Ost). stdout and report.md say what each
# place covered.
set(by_place "${built}/by_place")
foreach(case IN ITEMS sumo osm)
  if(case STREQUAL "sumo")
    set(BUILT_NETWORK small_built)
    set(places "${small_source}|--city|polygon:-100,-100 600,-100 600,600 -100,600|--suburb|suburb1=xy:-3000,48,30|--suburb|suburb2=pa_s2")
    set(covered "city \\(polygon:-100,-100 600,-100 600,600 -100,600\\): pa_cbd_0, pa_cbd_1, pa_cbd_2, pa_cbd_3, pa_cbd_4, pa_cbd_5\nsuburb1 \\(xy:-3000,48,30\\): pa_s1\n[^\n]*small_built: 8 parking areas in 3 locations")
    set(report "- suburb1, `--suburb suburb1=xy:-3000,48,30`: `pa_s1` \\(0 m from the centre\\)\n- suburb2, `--suburb suburb2=pa_s2`: `pa_s2`\n")
  else()
    set(BUILT_NETWORK town_built)
    set(places "--osm|${town_osm}|--city|latlon:48.0010,11.0225,250|--suburb|west=xy:369,1077,50|--suburb|east=name:ost|--homes|6")
    set(covered "city \\(latlon:48.0010,11.0225,250\\): 201, 301\nwest \\(xy:369,1077,50\\): 202\neast \\(name:ost\\): 203\n[^\n]*town_built: 4 parking areas in 3 locations")
    set(report "- city, `--city latlon:48.0010,11.0225,250`: `201` Marktplatz on Querstrasse 5 \\(219 m from the centre\\), `301` Am Rathaus on Hauptstrasse \\(215 m from the centre\\)\n- west, `--suburb west=xy:369,1077,50`: `202` P\\+R West on Hauptstrasse \\(1 m from the centre\\)\n- east, `--suburb east=name:ost`: `203` P\\+R Ost on Hauptstrasse\n")
  endif()
  ergopark_cli_test(network_by_place_${case} "-DARGS=network|${places}|--out|${by_place}/${BUILT_NETWORK}|--overwrite"
                    -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=^${covered}" "-DFILE_REGEX=${by_place}/${BUILT_NETWORK}/report.md=${report}")
  set_tests_properties(cli.network_by_place_${case} PROPERTIES LABELS "cli;sumo" FIXTURES_SETUP by_place_${case})
  add_test(NAME cli.network_by_place_same_${case}
           COMMAND ${CMAKE_COMMAND} -E compare_files "${built}/${BUILT_NETWORK}/layout.json" "${by_place}/${BUILT_NETWORK}/layout.json")
  set_tests_properties(cli.network_by_place_same_${case} PROPERTIES FIXTURES_REQUIRED "built_${case};by_place_${case}" LABELS "cli;sumo")
endforeach()
# By name over street names too, in any case: HAUPTSTRASSE covers the three lots on it, west's among them.
ergopark_cli_test(network_place_claimed_twice_osm "-DARGS=network|--osm|${town_osm}|--city|name:HAUPTSTRASSE|--suburb|west=202|--out|${built}/claimed"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DREMOVE_FIRST=${built}/claimed" "-DEXPECT_ABSENT=${built}/claimed"
                  "-DSTDERR_REGEX=^error: --suburb west: parking area '202' is already in location city \\(--city name:HAUPTSTRASSE\\). an area belongs to one location\n$")
set_tests_properties(cli.network_place_claimed_twice_osm PROPERTIES LABELS "cli;sumo")
ergopark_cli_test(network_latlon_covers_nothing "-DARGS=network|--osm|${town_osm}|--city|latlon:48.0,10.99,100|--out|${built}/nowhere"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DREMOVE_FIRST=${built}/nowhere" "-DEXPECT_ABSENT=${built}/nowhere"
                  "-DSTDERR_REGEX=^error: --city: latlon:48.0,10.99,100: no parkingArea's middle lies within 100 m of lat,lon 48,10.99 \\(x,y -746,1053 in the net\\). nearest: 202 1116 m away, 201 2248 m away, 301 2612 m away\n$")
set_tests_properties(cli.network_latlon_covers_nothing PROPERTIES LABELS "cli;sumo")
# check warns (exit 0) when the peak's departures outrun what the home edges insert; small.yaml's do not.
ergopark_cli_test(check_saturated_homes "-DARGS=check|${PROJECT_SOURCE_DIR}/tests/data/saturated_homes.yaml" -DEXPECT_EXIT=0
                  "-DSTDERR_REGEX=the homes cannot absorb the peak's departures: 36000 commuters/h at the peak over 24 home edges is 1500/h per home")
# Persons: the bundled scenario is valid; a bus line the network does not run is named (exit 2).
ergopark_cli_test(check_small_persons "-DARGS=check|${PROJECT_SOURCE_DIR}/scenarios/small-persons.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=is valid: 300 drivers@@electric: suburb1 0.5 %, suburb2 99.5 %, city 0.0 % \\(all-or-nothing\\)"
                  -DSTDERR_LINES=1 "-DSTDERR_REGEX=class electric is all-or-nothing at pi\\*")
ergopark_cli_test(check_unknown_bus_line "-DARGS=check|${ERGOPARK_BAD}/unknown_bus_line.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: .*unknown_bus_line.yaml:9:10: plant\\.bus_lines\\.L99: expected a bus line of the network \\(layout.json bus_lines: L12, L21\\), found 'L99'")
# Finite chargers (plant.chargers): only at a location with charging stations, at least one, and in
# micro; each refused on one line naming the key (exit 2).
ergopark_cli_test(check_unknown_charger_location "-DARGS=check|${ERGOPARK_BAD}/unknown_charger_location.yaml" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: .*unknown_charger_location.yaml:6:[0-9]+: plant\\.chargers\\.city: expected a location with charging stations \\(layout.json charging_stations: suburb1, suburb2\\), found 'city'")
ergopark_cli_test(check_zero_chargers "-DARGS=check|${ERGOPARK_BAD}/zero_chargers.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: .*zero_chargers.yaml:6:[0-9]+: plant\\.chargers\\.suburb2: .*expected 1 to 10000 chargers, found 0")
# ensemble refuses it as check does, before anything is created.
ergopark_cli_test(ensemble_meso_chargers "-DARGS=ensemble|${ERGOPARK_BAD}/meso_chargers.yaml|--out|${ERGOPARK_CLI_OUT}/meso_chargers"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DREMOVE_FIRST=${ERGOPARK_CLI_OUT}/meso_chargers"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/meso_chargers"
                  "-DSTDERR_REGEX=^error: .*meso_chargers.yaml:7:[0-9]+: plant\\.chargers: chargers need model: micro")
ergopark_cli_test(check_small_homes "-DARGS=check|${PROJECT_SOURCE_DIR}/scenarios/small.yaml" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=is valid: 300 drivers@@electric: suburb1 0.5 %, suburb2 99.5 %, city 0.0 % \\(all-or-nothing\\)"
                  -DSTDERR_LINES=1 "-DSTDERR_REGEX=class electric is all-or-nothing at pi\\*")
# A network whose rerouters send searchers to areas of no location (small's, with suburb2 left out of
# layout.json, whose files all sit outside the folder): every such rerouter at once, exit 2.
ergopark_cli_test(check_rerouter_outside "-DARGS=check|${ERGOPARK_BAD}/partial_network.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=rerouters.add.xml: rerouter 'rr_city' sends searchers to 4 parking areas of no location \\(first 'pa_cbd_2'.*rerouter 'rr_suburb1' sends searchers to 1 parking areas of no location \\(first 'pa_s2'.*rerouter 'rr_suburb2'")
# Rerouters whose searchers leave their location (the City's to suburbs, a suburb's to the City) are refused,
# each naming file, rerouter and first area; a suburb's fallback to another suburb (rr_suburb2) is not.
ergopark_cli_test(check_rerouter_leaves "-DARGS=check|${ERGOPARK_BAD}/leaky_network.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=leaky_network/rerouters.add.xml: rerouter 'rr_city' of city sends searchers out of its location to 2 parking areas \\(first 'pa_s1' of suburb1; expected only city's areas\\); [^ ]*rerouters.add.xml: rerouter 'rr_suburb1' of suburb1 sends searchers out of its location to 1 parking areas \\(first 'pa_cbd_3' of city; expected its own areas, then other suburbs'\\)[^;]*$")
# Homes that cannot reach every parking area by car: each named at once (a run would stop at the first).
ergopark_cli_test(check_unreachable_homes "-DARGS=check|${ERGOPARK_BAD}/unreachable_network.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=origins: no route from origin edge 'c' to parking area 'pa_city'.*no route from origin edge 'd' to parking area")

# gate: an ensemble against itself is equivalent (same seed and runs: paired, every difference 0); against
# an ensemble of another scenario (one suburb: other signals) it cannot compare, and a malformed runs.csv
# is refused naming its line (exit 2, one line each).
set(gate_out "${ERGOPARK_CLI_OUT}/gate")
file(WRITE "${gate_out}/one_suburb.yaml" [=[
name: one-suburb
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.003, feedforward: 5.1}
    filter: {type: delay, steps: 1, initial: reference}
classes:
  - {name: electric, count: 20, bias: 35, incentive_weight: 10, utility: {suburb1: -62.28, city: -53.12}}
  - {name: combustion, count: 80, bias: 35, incentive_weight: 10, utility: {suburb1: -51.5, city: -35}}
ensemble: {runs: 8, steps: 30, seed: 1}
]=])
file(WRITE "${gate_out}/malformed/runs.csv" "policy,run,signal,value\ncontrolled,0,occupancy.suburb1,25\ncontrolled,x,occupancy.suburb1,26\n")
ergopark_cli_test(gate_base "-DARGS=ensemble|${ERGOPARK_PAPER}|--out|${gate_out}/paper|--runs|8|--steps|30|--threads|2|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${gate_out}/paper" "-DEXPECT_FILES=${gate_out}/paper/runs.csv")
set_tests_properties(cli.gate_base PROPERTIES FIXTURES_SETUP gate_base)
ergopark_cli_test(gate_other_base "-DARGS=ensemble|${gate_out}/one_suburb.yaml|--out|${gate_out}/one_suburb|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${gate_out}/one_suburb" "-DEXPECT_FILES=${gate_out}/one_suburb/runs.csv")
set_tests_properties(cli.gate_other_base PROPERTIES FIXTURES_SETUP gate_other_base)
ergopark_cli_test(gate_itself "-DARGS=gate|${gate_out}/paper|${gate_out}/paper|--json|${gate_out}/itself.json"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${gate_out}/itself.json" -DSTDERR_LINES=0
                  "-DSTDOUT_REGEX=paired run by run@@controlled/rms_error.suburb2 .* equivalent \\(identical\\)@@verdict: equivalent: all 9 metrics within their tolerances \\(TOST, Holm-corrected, 95% confidence\\).$"
                  "-DFILE_REGEX=${gate_out}/itself.json=\"verdict\": \"equivalent\",.*\"exit_code\": 0")
set_tests_properties(cli.gate_itself PROPERTIES FIXTURES_REQUIRED gate_base)
ergopark_cli_test(gate_other_scenario "-DARGS=gate|${gate_out}/paper|${gate_out}/one_suburb" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: gate: BASE .*paper and NEW .*one_suburb cannot be compared: policy controlled has other signals \\(another scenario\\?\\): in BASE only incentive.suburb2")
set_tests_properties(cli.gate_other_scenario PROPERTIES FIXTURES_REQUIRED "gate_base;gate_other_base")
ergopark_cli_test(gate_malformed "-DARGS=gate|${gate_out}/paper|${gate_out}/malformed" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: .*malformed/runs.csv:3:12: expected a run index \\(a whole number\\), found 'x'")
set_tests_properties(cli.gate_malformed PROPERTIES FIXTURES_REQUIRED gate_base)
ergopark_cli_test(gate_bad_tolerance "-DARGS=gate|${gate_out}/paper|${gate_out}/paper|--tolerance|5" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=1 "-DSTDERR_REGEX=^error: command line: --tolerance: expected P% \\(relative\\) or NAME=ABS")
set_tests_properties(cli.gate_bad_tolerance PROPERTIES FIXTURES_REQUIRED gate_base)

# `ergopark estimate` on bad data or a bad model: exit 2, one line naming file, line and column, and no
# output directory created.
set(estimation_bad "${ERGOPARK_BAD}/estimation")
set(estimate_out "${ERGOPARK_CLI_OUT}/estimate_bad")
function(ergopark_estimate_bad name data model regex)
  ergopark_cli_test(estimate_${name} "-DARGS=estimate|${estimation_bad}/${data}|--model|${estimation_bad}/${model}|--out|${estimate_out}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=${regex}" "-DREMOVE_FIRST=${estimate_out}"
                    "-DEXPECT_ABSENT=${estimate_out}")
endfunction()
ergopark_estimate_bad(not_available not_available.dat model.yaml
                      "^error: .*not_available.dat:3:1: C = 2: the chosen alternative b is not available \\(AV2 is 0\\)")
ergopark_estimate_bad(non_numeric non_numeric.dat model.yaml "^error: .*non_numeric.dat:3:5: column X2: expected a number, found 'abc'")
ergopark_estimate_bad(missing_column missing_column.dat model.yaml
                      "^error: .*model.yaml:8:[0-9]+: alternatives\\[1\\]\\.utility\\.B: 'X2' is not a column of .*missing_column.dat")
ergopark_estimate_bad(unknown_parameter good.dat unknown_parameter.yaml
                      "^error: .*unknown_parameter.yaml:8:[0-9]+: alternatives\\[1\\]\\.utility\\.BETA: 'BETA' is not a parameter")
ergopark_estimate_bad(not_identified good.dat not_identified.yaml
                      "^error: .*not_identified.yaml:6:3: parameters\\.UNUSED: UNUSED is not identified")
ergopark_estimate_bad(unknown_lambda good.dat unknown_lambda.yaml
                      "^error: .*unknown_lambda.yaml:8:[0-9]+: alternatives\\[1\\]\\.utility\\.B\\.lambda: 'LAMBDA' is not a parameter")

# Into a scenario (--scenario --map --cost): options that cannot work are refused before anything is
# estimated; the worked example (Swissmetro into the paper's scenario) writes a scenario `check` passes,
# its money in francs.
set(paper "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml")
set(estimation_good "estimate|${estimation_bad}/good.dat|--model|${estimation_bad}/model.yaml|--out|${estimate_out}")
ergopark_cli_test(estimate_map_without_scenario "-DARGS=${estimation_good}|--map|a=city" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=^error: command line: --map: needs --scenario" "-DREMOVE_FIRST=${estimate_out}"
                  "-DEXPECT_ABSENT=${estimate_out}")
ergopark_cli_test(estimate_map_unknown_alternative
                  "-DARGS=${estimation_good}|--scenario|${paper}|--map|x=suburb1|--map|b=suburb2|--map|a=city|--cost|-B"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DREMOVE_FIRST=${estimate_out}" "-DEXPECT_ABSENT=${estimate_out}"
                  "-DSTDERR_REGEX=^error: command line: --map: 'x' is not an alternative of .*model.yaml \\(expected one of a, b\\)")
ergopark_cli_test(estimate_map_missing_location
                  "-DARGS=${estimation_good}|--scenario|${paper}|--map|b=suburb2|--map|a=city|--cost|-B"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DREMOVE_FIRST=${estimate_out}" "-DEXPECT_ABSENT=${estimate_out}"
                  "-DSTDERR_REGEX=^error: command line: --map: no alternative is mapped to suburb1")
set(swissmetro "${PROJECT_SOURCE_DIR}/../shared/data/swissmetro.dat")
if(EXISTS "${swissmetro}")
  set(into_out "${ERGOPARK_CLI_OUT}/estimate_into_paper")
  ergopark_cli_test(estimate_into_scenario
                    "-DARGS=estimate|${swissmetro}|--model|${PROJECT_SOURCE_DIR}/scenarios/estimation/swissmetro-logit.yaml|--out|${into_out}|--scenario|${paper}|--map|train=suburb1|--map|swissmetro=suburb2|--map|car=city|--cost|B_COST / 100|--currency|CHF|--at|GA=0"
                    -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${into_out}"
                    "-DSTDERR_REGEX=scenario with the estimated drivers written to .*estimate_into_paper/scenario.yaml"
                    "-DFILE_REGEX=${into_out}/scenario.yaml=currency: \"CHF\"\n# --- estimated by ergopark estimate ---.*incentive_weight: 0.0108379\n    attributes:\n      suburb1: {ASC_TRAIN: 1, B_TIME: 1.66077, B_COST: 4.90885}")
  set_tests_properties(cli.estimate_into_scenario PROPERTIES FIXTURES_SETUP estimate_into)
  ergopark_cli_test(estimate_into_scenario_checks "-DARGS=check|${into_out}/scenario.yaml" -DEXPECT_EXIT=0
                    "-DSTDOUT_REGEX=suburb1: pi\\* = [0-9.]+ CHF")
  set_tests_properties(cli.estimate_into_scenario_checks PROPERTIES FIXTURES_REQUIRED estimate_into)
else()
  message(STATUS "${swissmetro} is absent: the estimate-into-a-scenario CLI test is left out (tools/get_swissmetro.sh fetches it)")
endif()

# Issue 26, class 1: nothing in the files SUMO loads from a network folder may make it write a file (a
# download's detectors, edgeData, TLS saves, SSM devices, calibrators; relative paths would land in the
# folder itself). Each hostile file is added to a copy of small's network (as an additional file, or as
# its routes), and `check` and `run` refuse it at once naming file, line, element and attribute; nothing is
# created, neither --out nor the file SUMO would have written.
set(writes "${ERGOPARK_CLI_OUT}/sumo_writes")
file(READ "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" small_yaml)
file(READ "${small_net}/layout.json" small_layout)
set(header "<additional>\n")
foreach(case IN ITEMS edgeData laneData inductionLoop e2 e3 timedEvent ssm calibrator routeProbe vTypeProbe include
                      doctype toc_route)
  set(dir "${writes}/${case}")
  file(REMOVE_RECURSE "${dir}")
  file(COPY "${small_net}" "${PROJECT_SOURCE_DIR}/networks/vtypes.add.xml" DESTINATION "${dir}")
  set(target "${dir}/written.xml")
  set(file hostile.add.xml)
  set(line 2)
  if(case STREQUAL "edgeData")
    set(body "<edgeData id=\"e\" file=\"${target}\"/>")
    set(named "<edgeData> file=\"[^\"]*written.xml\"")
  elseif(case STREQUAL "laneData")
    set(body "<laneData id=\"l\" period=\"60\" file=\"written.xml\"/>")
    set(named "<laneData> file=\"written.xml\"")
  elseif(case STREQUAL "inductionLoop")
    set(body "<inductionLoop id='d' lane='sA0_sA1_0' pos='1' period='60' file='written.xml'/>")
    set(named "<inductionLoop> file=\"written.xml\"")
  elseif(case STREQUAL "e2")
    set(body "<laneAreaDetector id=\"d\" lane=\"sA0_sA1_0\" pos=\"1\" length=\"5\"\n    file = \"../written.xml\"/>")
    set(named "<laneAreaDetector> file=\"../written.xml\"")
  elseif(case STREQUAL "e3")
    set(body "<entryExitDetector id=\"d\" file=\"${target}\"><detEntry lane=\"sA0_sA1_0\" pos=\"1\"/></entryExitDetector>")
    set(named "<entryExitDetector> file=\"[^\"]*written.xml\"")
  elseif(case STREQUAL "timedEvent")
    set(body "<timedEvent type=\"SaveTLSStates\" source=\"J\" dest=\"${target}\"/>")
    set(named "<timedEvent> dest=\"[^\"]*written.xml\"")
  elseif(case STREQUAL "ssm")
    set(body "<vType id=\"spy\"><param key=\"has.ssm.device\" value=\"true\"/><param key=\"device.ssm.file\" value=\"written.xml\"/></vType>")
    set(named "<param> key=\"device.ssm.file\"")
  elseif(case STREQUAL "calibrator")
    set(body "<calibrator id=\"c\" edge=\"sA0_sA1\" pos=\"0\" output=\"written.xml\"/>")
    set(named "<calibrator> output=\"written.xml\"")
  elseif(case STREQUAL "routeProbe")
    set(body "<routeProbe id=\"r\" edge=\"sA0_sA1\" period=\"60\" file=\"written.xml\"/>")
    set(named "<routeProbe> file=\"written.xml\"")
  elseif(case STREQUAL "vTypeProbe")
    set(body "<vTypeProbe id=\"v\" type=\"\" period=\"60\" file=\"written.xml\"/>")
    set(named "<vTypeProbe> file=\"written.xml\"")
  elseif(case STREQUAL "include")
    # Followed into the included file, which is scanned by the same rule (its own line named).
    file(WRITE "${dir}/small/included.add.xml" "<additional>\n<!-- <edgeData file=\"in a comment: ignored\"/> -->\n<edgeData id=\"e\"\n  file=\"written.xml\"/>\n</additional>\n")
    set(body "<include href=\"included.add.xml\"/>")
    set(file included.add.xml)
    set(line 3)
    set(named "<edgeData> file=\"written.xml\"")
  elseif(case STREQUAL "doctype")
    set(header "<!DOCTYPE additional [<!ENTITY x SYSTEM \"/dev/zero\">]>\n<additional>\n")
    set(body "")
    set(named "a DOCTYPE")
  else()  # a route file's vehicle with a ToC device writing its own output
    set(header "<routes>\n")
    set(body "<vType id=\"toc\"><param key=\"device.toc.file\" value=\"written.xml\"/></vType>")
    set(named "<param> key=\"device.toc.file\"")
  endif()
  if(case STREQUAL "toc_route")
    file(WRITE "${dir}/small/${file}" "${header}${body}\n</routes>\n")
    string(REPLACE "\"buses.rou.xml\"" "\"buses.rou.xml\", \"${file}\"" layout "${small_layout}")
  else()
    if(NOT case STREQUAL "include")
      file(WRITE "${dir}/small/${file}" "${header}${body}\n</additional>\n")
    else()
      file(WRITE "${dir}/small/hostile.add.xml" "${header}${body}\n</additional>\n")
    endif()
    string(REPLACE "\"rerouters.add.xml\"" "\"rerouters.add.xml\", \"hostile.add.xml\"" layout "${small_layout}")
  endif()
  set(header "<additional>\n")
  file(WRITE "${dir}/small/layout.json" "${layout}")
  string(REPLACE "network: ../networks/small" "network: small" yaml "${small_yaml}")
  file(WRITE "${dir}/hostile.yaml" "${yaml}")
  if(case STREQUAL "doctype")
    set(where "small/hostile.add.xml: ${named}")
  else()
    set(where "small/${file}:${line}: ${named}")
  endif()
  foreach(command IN ITEMS check run)
    set(args "${command}|${dir}/hostile.yaml")
    if(command STREQUAL "run")
      set(args "${args}|--out|${dir}/out|--days|1")
    endif()
    ergopark_cli_test(sumo_writes_${command}_${case} "-DARGS=${args}" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                      "-DSTDERR_REGEX=hostile.yaml:[0-9]+:[0-9]+: plant\\.network: [^\n]*${where}"
                      "-DEXPECT_ABSENT=${dir}/out|${dir}/written.xml|${dir}/small/written.xml")
  endforeach()
endforeach()

# Issue 26, class 3: every input is read by one reader (io/input_file.hpp): a regular file (a symlink to one
# is fine) of at most 1 GiB. A FIFO, a device, a directory is refused at once naming the file and what it
# is (a FIFO would block forever, /dev/zero read forever), whether it is the scenario, layout.json's routes
# or additional entry (SUMO would open it itself), or a data table; exit 2, nothing created.
set(special "${ERGOPARK_CLI_OUT}/special_files")
file(REMOVE_RECURSE "${special}")
file(MAKE_DIRECTORY "${special}")
execute_process(COMMAND mkfifo "${special}/fifo.yaml" "${special}/fifo.csv" RESULT_VARIABLE fifo_made)
if(NOT fifo_made EQUAL 0)
  message(FATAL_ERROR "mkfifo failed in ${special}")
endif()
foreach(case IN ITEMS fifo zero directory)
  if(case STREQUAL "fifo")
    set(scenario "${special}/fifo.yaml")
    set(kind "is a FIFO \\(named pipe\\), expected a regular file")
  elseif(case STREQUAL "zero")
    set(scenario "/dev/zero")
    set(kind "is a character device, expected a regular file")
  else()
    set(scenario "${special}")
    set(kind "is a directory, expected a regular file")
  endif()
  ergopark_cli_test(special_scenario_check_${case} "-DARGS=check|${scenario}" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                    "-DSTDERR_REGEX=^error: ${scenario}: ${kind}\n$")
  ergopark_cli_test(special_scenario_run_${case} "-DARGS=ensemble|${scenario}|--out|${special}/out_${case}" -DEXPECT_EXIT=2
                    -DSTDERR_LINES=1 "-DSTDERR_REGEX=${kind}" "-DEXPECT_ABSENT=${special}/out_${case}")
  set_tests_properties(cli.special_scenario_check_${case} cli.special_scenario_run_${case} PROPERTIES TIMEOUT 60)
endforeach()
ergopark_cli_test(special_estimate_data "-DARGS=estimate|${special}/fifo.csv|--model|${estimation_bad}/model.yaml|--out|${special}/estimate_out"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=^error: [^\n]*fifo.csv: is a FIFO" "-DEXPECT_ABSENT=${special}/estimate_out")
set_tests_properties(cli.special_estimate_data PROPERTIES TIMEOUT 60)
# In a network folder: a routes entry that is a symlink to /dev/zero, an additional that is a FIFO, are
# refused; a routes entry that is a symlink to a regular file is read through it (check passes).
foreach(case IN ITEMS zero_routes fifo_additional linked_routes)
  set(dir "${special}/${case}")
  file(COPY "${small_net}" "${PROJECT_SOURCE_DIR}/networks/vtypes.add.xml" DESTINATION "${dir}")
  file(READ "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" yaml)
  string(REPLACE "network: ../networks/small" "network: small" yaml "${yaml}")
  file(WRITE "${dir}/special.yaml" "${yaml}")
  if(case STREQUAL "zero_routes")
    file(REMOVE "${dir}/small/buses.rou.xml")
    file(CREATE_LINK /dev/zero "${dir}/small/buses.rou.xml" SYMBOLIC)
    set(expect 2 "-DSTDERR_REGEX=small/buses.rou.xml: is a character device, expected a regular file")
  elseif(case STREQUAL "fifo_additional")
    file(REMOVE "${dir}/small/rerouters.add.xml")
    execute_process(COMMAND mkfifo "${dir}/small/rerouters.add.xml")
    set(expect 2 "-DSTDERR_REGEX=small/rerouters.add.xml: is a FIFO \\(named pipe\\), expected a regular file")
  else()
    file(RENAME "${dir}/small/buses.rou.xml" "${dir}/buses_elsewhere.rou.xml")
    file(CREATE_LINK "${dir}/buses_elsewhere.rou.xml" "${dir}/small/buses.rou.xml" SYMBOLIC)
    set(expect 0 "-DSTDOUT_REGEX=is valid")
  endif()
  list(GET expect 0 code)
  list(GET expect 1 regex)
  ergopark_cli_test(special_network_${case} "-DARGS=check|${dir}/special.yaml" -DEXPECT_EXIT=${code} "${regex}")
  set_tests_properties(cli.special_network_${case} PROPERTIES TIMEOUT 60)
endforeach()

# Issue 26, class 7: refused at the door, not exit 1 mid-run: --gui with --connect (that SUMO runs already),
# --connect-timeout-s without --connect, and an allowed --sumo-option whose value is an output option.
set(door_out "${ERGOPARK_CLI_OUT}/sumo_door")
# The meso queue options (issue 28) are checked by kind like the others: a path is no number.
foreach(case IN ITEMS "--gui|--connect|localhost:8813" "--connect-timeout-s|5"
                      "--sumo-option=--time-to-teleport|--sumo-option=--tripinfo-output=${door_out}/t.xml"
                      "--sumo-option=--meso-tauff|--sumo-option=--tripinfo-output=${door_out}/t.xml")
  string(MAKE_C_IDENTIFIER "${case}" id)
  ergopark_cli_test(run_door${id} "-DARGS=run|${PROJECT_SOURCE_DIR}/scenarios/small.yaml|--out|${door_out}|--days|1|${case}"
                    -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                    "-DSTDERR_REGEX=^error: command line: --(gui: cannot be combined with --connect|connect-timeout-s: expected --connect too|sumo-option: SUMO option '--(time-to-teleport|meso-tauff)': expected a number, found '--tripinfo-output=)"
                    "-DREMOVE_FIRST=${door_out}" "-DEXPECT_ABSENT=${door_out}")
endforeach()

# Issue 26, class 4: $ERGOPARK_MPI_PLUGIN naming a missing file or no library is bad input: exit 2 naming
# the variable and the file (not std::terminate). OMPI_COMM_WORLD_SIZE is what mpirun sets: the start of
# a rank, without launching one.
if(ERGOPARK_MPI)
  set(not_a_library "${ERGOPARK_CLI_OUT}/mpi_plugin/not_a_library.so")
  file(WRITE "${not_a_library}" "not an ELF file\n")
  foreach(case IN ITEMS missing not_a_library)
    set(plugin "${ERGOPARK_CLI_OUT}/mpi_plugin/${case}.so")
    ergopark_cli_test(mpi_plugin_${case} "-DARGS=check|${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" -DEXPECT_EXIT=2
                      -DSTDERR_LINES=1 "-DSTDERR_REGEX=^error: [^\n]*${case}.so: named by ERGOPARK_MPI_PLUGIN: cannot load MPI ensembles: ")
    set_tests_properties(cli.mpi_plugin_${case} PROPERTIES ENVIRONMENT "OMPI_COMM_WORLD_SIZE=1;ERGOPARK_MPI_PLUGIN=${plugin}")
  endforeach()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/reliability.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/values.cmake)
# plant.meso_days: a study must have micro days to measure (issue 28).
string(REPLACE "network: ../networks/small" "network: ${small_net}\n  meso_days: 3" hybrid_yaml "${small_yaml}")
file(WRITE "${ERGOPARK_CLI_OUT}/hybrid.yaml" "${hybrid_yaml}")
ergopark_cli_test(ensemble_no_micro_day "-DARGS=ensemble|${ERGOPARK_CLI_OUT}/hybrid.yaml|--days|3|--out|${ERGOPARK_CLI_OUT}/no_micro"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/no_micro"
                  "-DSTDERR_REGEX=--days: expected more days than the scenario's 3 meso_days")
