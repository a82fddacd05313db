# Issue 26, classes 5-7: hostile values are refused at load (exit 2, one line per problem naming the
# file, line and key) by one count reader (io/count.hpp) and cross-field checks of every value in force.
set(hostile "${ERGOPARK_BAD}/input")
function(ergopark_hostile name file regex)
  ergopark_cli_test(check_${name} "-DARGS=check|${hostile}/${file}" -DEXPECT_EXIT=2 "-DSTDERR_REGEX=${regex}" ${ARGN})
endfunction()
ergopark_hostile(count_huge count_huge.yaml
                 "count_huge.yaml:11:[0-9]+: classes\\[0\\]\\.count: expected 1 to 1000000 drivers, found 9223372036854775807" -DSTDERR_LINES=1)
ergopark_hostile(count_fraction count_fraction.yaml
                 "count_fraction.yaml:11:[0-9]+: classes\\[0\\]\\.count: expected a whole number from 1 to 1000000, found '250.7'" -DSTDERR_LINES=1)
ergopark_hostile(event_reference_above_n event_reference_above_n.yaml
                 "events: expected a reference <= the number of drivers 600 from step 5 on, found 700 for north")
ergopark_hostile(event_sum_above_n event_sum_above_n.yaml
                 "events: expected references summing to at most the number of drivers 600 from step 5 on, found 620" -DSTDERR_LINES=1)
ergopark_hostile(count_event_below count_event_below.yaml
                 "events: expected a reference <= the number of drivers 130 from step 5 on, found 160 for east")
ergopark_hostile(band_initial_outside band_initial_outside.yaml
                 "policies\\[0\\]\\.initial: expected an incentive within the limits \\[0, 10\\], found 50 for north")
ergopark_hostile(relief_split relief_split.yaml
                 "policies\\[0\\]\\.split: expected shares summing to 1 \\(or split: jacobian\\), found 0.7 \\+ 0.4 \\+ 0.3 summing to 1.4" -DSTDERR_LINES=1)
ergopark_hostile(duplicate_key duplicate_key.yaml "duplicate_key.yaml:16:1: ensemble: duplicate key \\(first at line 15\\)" -DSTDERR_LINES=1)
ergopark_hostile(two_documents two_documents.yaml "two_documents.yaml:[0-9]+:[0-9]+: file holds more than one YAML document" -DSTDERR_LINES=1)
ergopark_hostile(chargers_2_31 chargers_2_31.yaml "plant\\.chargers\\.suburb2: expected 1 to 10000 chargers, found 2147483648" -DSTDERR_LINES=1)
ergopark_hostile(chargers_list chargers_list.yaml "chargers_list.yaml:6:[0-9]+: plant\\.chargers: expected a mapping, found a list" -DSTDERR_LINES=1)
ergopark_hostile(bus_lines_list bus_lines_list.yaml "bus_lines_list.yaml:6:[0-9]+: plant\\.bus_lines: expected a mapping, found a list" -DSTDERR_LINES=1)
ergopark_hostile(bus_period_tiny bus_period_tiny.yaml
                 "plant\\.bus_lines\\.L12\\.period_s: expected a headway from the step length 1 s to day_end_s [0-9]+ s, found 1e-06" -DSTDERR_LINES=1)
ergopark_hostile(bus_capacity_wraps bus_capacity_wraps.yaml
                 "plant\\.bus_lines\\.L12\\.capacity: expected 1 to 10000 persons, found 4294967297" -DSTDERR_LINES=1)
# The CLI's largest seed is a scenario's too (one reader).
ergopark_cli_test(check_seed_max "-DARGS=check|${hostile}/seed_max.yaml" -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=is valid")
# Positional arguments may follow a list option; a floating option refuses NaN before anything is written.
set(after_list_out "${ERGOPARK_CLI_OUT}/scenario_after_list")
ergopark_cli_test(compare_scenario_after_list
                  "-DARGS=compare|--policies|controlled,none|${ERGOPARK_PAPER}|--out|${after_list_out}|--runs|2|--steps|3|--quiet"
                  -DEXPECT_EXIT=0 "-DREMOVE_FIRST=${after_list_out}" "-DFILE_REGEX=${after_list_out}/comparison.md=\\| controlled \\|")
set(nan_out "${ERGOPARK_CLI_OUT}/tune_nan/t.yaml")
ergopark_cli_test(tune_spread_nan "-DARGS=tune|${ERGOPARK_PAPER}|--out|${nan_out}|--spread|nan" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=--spread: expected a finite number, found 'nan'" "-DEXPECT_ABSENT=${nan_out}")
ergopark_cli_test(network_cbd_radius_nan "-DARGS=network|--net|x.net.xml|--city|a|--out|${ERGOPARK_CLI_OUT}/net_nan|--cbd-radius|nan"
                  -DEXPECT_EXIT=2 "-DSTDERR_REGEX=--cbd-radius: expected a finite number, found 'nan'"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/net_nan")
ergopark_cli_test(network_suburb_climbs "-DARGS=network|--net|x.net.xml|--city|a|--suburb|../x=b|--out|${ERGOPARK_CLI_OUT}/net_climb"
                  -DEXPECT_EXIT=2 "-DSTDERR_REGEX=--suburb: expected a NAME of letters, digits, '_' or '-' starting with a letter.*found '../x'"
                  "-DEXPECT_ABSENT=${ERGOPARK_CLI_OUT}/net_climb")
ergopark_hostile(drivers_total drivers_total.yaml
                 "drivers_total.yaml:11:[0-9]+: classes: expected at most 1000000 drivers in all classes together, found 1200000" -DSTDERR_LINES=1)
# `check` of 300 suburbs took over ten minutes (the operating point's search built the response's
# (M+1)^2 matrices at every point of every bisection): it now takes about a second. The timeout is a hang
# guard far above that, not a benchmark.
set(many "${ERGOPARK_CLI_OUT}/many_suburbs.yaml")
set(many_text "name: many\nplant: {type: abstract}\ncity: city\nsuburbs:\n")
set(many_utility "")
foreach(j RANGE 299)
  string(APPEND many_text "  - {name: s${j}, reference: 1, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0045, "
                          "feedforward: 1}, filter: {type: delay, steps: 1, initial: reference}}\n")
  string(APPEND many_utility "s${j}: -5, ")
endforeach()
string(APPEND many_text "classes:\n  - {name: all, count: 1000, incentive_weight: 1, utility: {${many_utility}city: -3}}\n")
file(WRITE "${many}" "${many_text}")
ergopark_cli_test(check_300_suburbs "-DARGS=check|${many}" -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=300 suburbs and the city")
set_tests_properties(cli.check_300_suburbs PROPERTIES TIMEOUT 300)
# Beyond 8 suburbs a row of J and a model error's effects are summarised by their largest entry: 300
# suburbs' lists of 300 made the report 2.6 MB.
ergopark_cli_test(check_300_suburbs_summarised "-DARGS=check|${many}" -DEXPECT_EXIT=0
                  "-DSTDOUT_REGEX=row of J: largest other [-0-9.e]+ \\(s[0-9]+ of 300 suburbs\\).*s299 liked 1 less by every class: at a constant pi\\* largest [-0-9.e]+ \\(s[0-9]+ of 300 suburbs\\)")
set_tests_properties(cli.check_300_suburbs_summarised PROPERTIES TIMEOUT 300)
# Class 8: tune on degenerate inputs. A reference of 0 is refused (nothing written); two drivers get
# their design with a note that its linear predictions cannot hold.
set(tune_zero "${ERGOPARK_CLI_OUT}/tune_degenerate/zero.yaml")
ergopark_cli_test(tune_reference_zero "-DARGS=tune|${hostile}/tune_reference_zero.yaml|--out|${tune_zero}" -DEXPECT_EXIT=2
                  -DSTDERR_LINES=1 "-DEXPECT_ABSENT=${tune_zero}"
                  "-DSTDERR_REGEX=tune_reference_zero.yaml:[0-9]+:[0-9]+: suburbs\\[0\\]\\.reference: expected a reference an incentive within the limits reaches.*found 0 ")
set(tune_two "${ERGOPARK_CLI_OUT}/tune_degenerate/two.yaml")
ergopark_cli_test(tune_two_drivers "-DARGS=tune|${hostile}/tune_two_drivers.yaml|--out|${tune_two}" -DEXPECT_EXIT=0
                  "-DREMOVE_FIRST=${tune_two}"
                  "-DFILE_REGEX=${tune_two}=# Note: suburb1: its binomial floor is 0.5[0-9]* vehicles, so its occupancy takes only a few values")
# Class 6: a bus line ID names stats.csv columns (bus_load_max.LINE): one with a comma or a quote is
# refused at load, naming layout.json's key, rather than breaking the file.
foreach(case IN ITEMS comma quote)
  set(dir "${ERGOPARK_CLI_OUT}/csv_ids/${case}")
  file(REMOVE_RECURSE "${dir}")
  file(COPY "${small_net}" DESTINATION "${dir}/networks")
  file(COPY "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" DESTINATION "${dir}/scenarios")
  if(case STREQUAL "comma")
    set(id "L,12")
  else()
    set(id "L\\\"12")
  endif()
  file(READ "${dir}/networks/small/layout.json" layout)
  string(REPLACE "\"L12\"" "\"${id}\"" layout "${layout}")
  file(WRITE "${dir}/networks/small/layout.json" "${layout}")
  ergopark_cli_test(check_bus_line_${case} "-DARGS=check|${dir}/scenarios/small.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                    "-DSTDERR_REGEX=layout.json: bus_lines: expected a line ID without commas, quotes or control characters")
endforeach()
# Class 7: a name that climbs out of a folder (suburbs name files and columns) is refused.
file(READ "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" paper_yaml)
string(REPLACE "suburb1" "../x" climbing "${paper_yaml}")
file(WRITE "${ERGOPARK_CLI_OUT}/climbing_name.yaml" "${climbing}")
ergopark_cli_test(check_name_climbs "-DARGS=check|${ERGOPARK_CLI_OUT}/climbing_name.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=suburbs\\[0\\]\\.name: expected a name of letters, digits, '_' or '-' starting with a letter, found '../x'")
# Found by the fuzzer: a SUMO scenario without classes read `classes` through a const node (an invalid
# node, "invalid node; first invalid key", exit 1); it is one more missing key.
file(WRITE "${ERGOPARK_CLI_OUT}/sumo_no_classes.yaml"
     "name: partial\nplant: {type: sumo, network: ${small_net}}\ncity: city\nsuburbs:\n"
     "  - {name: suburb1, reference: 25, controller: {type: lag, alpha: 0, beta: 0.9, kappa: 0.1}, filter: {type: delay, steps: 1}}\n")
ergopark_cli_test(check_sumo_no_classes "-DARGS=check|${ERGOPARK_CLI_OUT}/sumo_no_classes.yaml" -DEXPECT_EXIT=2
                  "-DSTDERR_REGEX=sumo_no_classes.yaml:1:1: classes: missing \\(required\\)")
