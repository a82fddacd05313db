# Issue 26 (reliability, round 3) through the binary. Class 2: an output is never an input, a source
# folder, a device or a directory another ergopark is writing; a refusal is exit 2 with nothing created
# or removed. The inputs
# are copies in the build tree, so that a regression deletes a copy, never the repository's files.
set(guarded "${ERGOPARK_CLI_OUT}/guarded")
file(REMOVE_RECURSE "${guarded}")
file(COPY "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" "${PROJECT_SOURCE_DIR}/scenarios/small.yaml"
     DESTINATION "${guarded}/scenarios")
file(COPY "${PROJECT_SOURCE_DIR}/networks/small" "${PROJECT_SOURCE_DIR}/networks/vtypes.add.xml"
     DESTINATION "${guarded}/networks")
set(guarded_paper "${guarded}/scenarios/paper.yaml")
set(guarded_small "${guarded}/scenarios/small.yaml")

# --out holding the scenario (its folder), with --overwrite: refused, the scenario kept.
ergopark_cli_test(out_holds_scenario "-DARGS=ensemble|${guarded_paper}|--out|${guarded}/scenarios|--overwrite|--runs|2|--steps|2"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--out: .*scenarios: holds .*paper.yaml, an input of this command"
                  "-DEXPECT_FILES=${guarded_paper}|${guarded_small}")
# --out the scenario's network folder, or a folder inside it: refused, the network kept.
ergopark_cli_test(out_is_network "-DARGS=compare|${guarded_small}|--out|${guarded}/networks/small|--overwrite|--days|1"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--out: .*networks/small: holds .*networks/small"
                  "-DEXPECT_FILES=${guarded}/networks/small/small.net.xml|${guarded}/networks/small/layout.json")
ergopark_cli_test(out_inside_network "-DARGS=run|${guarded_small}|--out|${guarded}/networks/small/results|--days|1"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=is inside .*networks/small, an input folder of this command"
                  "-DEXPECT_ABSENT=${guarded}/networks/small/results")
# An output file that is an input, or a device: refused before anything is written.
ergopark_cli_test(probabilities_out_is_scenario "-DARGS=probabilities|${guarded_paper}|--out|${guarded_paper}"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--out: .*paper.yaml: is .*paper.yaml, an input of this command"
                  "-DFILE_REGEX=${guarded_paper}=controller:")
ergopark_cli_test(tune_out_is_network_file "-DARGS=tune|${guarded_small}|--out|${guarded}/networks/small/layout.json"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--out: .*layout.json: is .*layout.json, an input of this command"
                  "-DFILE_REGEX=${guarded}/networks/small/layout.json=\"locations\"")
ergopark_cli_test(tune_out_device "-DARGS=tune|${guarded_paper}|--out|/dev/full" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=--out: /dev/full: exists and is a character device, not a file ergopark may replace")
ergopark_cli_test(probabilities_out_directory "-DARGS=probabilities|${guarded_paper}|--out|${guarded}/scenarios"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=exists and is a directory")
# network: --out holding the source net (with --overwrite) is refused, the sources kept.
ergopark_cli_test(network_out_holds_source "-DARGS=network|--net|${guarded}/networks/small/small.net.xml|--additional|${guarded}/networks/small/parking.add.xml|--city|pa_cbd_0|--suburb|s1=pa_s1|--out|${guarded}/networks/small|--overwrite"
                  -DEXPECT_EXIT=2 -DSTDERR_LINES=1 "-DSTDERR_REGEX=--out: .*networks/small' holds .*small.net.xml, a source of this build"
                  "-DEXPECT_FILES=${guarded}/networks/small/small.net.xml|${guarded}/networks/small/parking.add.xml")

# Two writers of one --out: while another process holds its lock (flock(1) here, as a running ergopark
# would), ensemble --overwrite is refused and removes nothing.
set(locked "${ERGOPARK_CLI_OUT}/locked")
add_test(NAME cli.out_locked
         COMMAND ${CMAKE_COMMAND} -E env sh -c "rm -rf '${locked}' && mkdir -p '${locked}' && echo kept > '${locked}/earlier.txt' && flock -n '${locked}' '$<TARGET_FILE:ergopark>' ensemble '${guarded_paper}' --out '${locked}' --overwrite --runs 2 --steps 2 --quiet 2>&1; echo exit=$?; cat '${locked}/earlier.txt'")
set_tests_properties(cli.out_locked PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "another ergopark process is writing there.*exit=2.*kept")

# Class 4: more threads than the system will start (here a 2 GB address-space limit, as a small container
# would set) is not a crash: the threads that started share the runs, with a warning, and the results
# are those of any thread count.
add_test(NAME cli.threads_beyond_limit
         COMMAND sh -c "ulimit -v 2000000 && '$<TARGET_FILE:ergopark>' ensemble '${ERGOPARK_PAPER}' --out '${ERGOPARK_CLI_OUT}/threads_beyond_limit' --overwrite --threads 1024 --runs 20000 --steps 2 --quiet 2>&1; echo exit=$?")
set_tests_properties(cli.threads_beyond_limit PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "started [0-9]+ of 1024 threads.*exit=0")

# Class 7: SIGINT or SIGTERM while `network` builds (signalled once its staging folder exists, netconvert
# of the town under way) exits 130, removes the staging folder and leaves --out as it was (the old folder
# with --overwrite). INT goes to ergopark's process group, as Ctrl-C does; TERM to ergopark alone, which
# passes it on to the tool.
set(interrupted_net "${ERGOPARK_CLI_OUT}/interrupted_network")
foreach(signal IN ITEMS INT TERM)
  if(signal STREQUAL "INT")
    set(whom "-$pid")
  else()
    set(whom "$pid")
  endif()
  add_test(NAME cli.network_interrupted_${signal}
           COMMAND sh -c "rm -rf '${interrupted_net}' && mkdir -p '${interrupted_net}/town' && echo old > '${interrupted_net}/town/old.txt'
setsid '$<TARGET_FILE:ergopark>' network --osm '${PROJECT_SOURCE_DIR}/tests/data/osm/town.osm.xml' --city 201,301 --suburb west=202 --suburb east=203 --homes 6 --out '${interrupted_net}/town' --overwrite 2>&1 &
pid=$!
i=0
while [ $i -lt 600 ] && ! ls -d '${interrupted_net}'/.town.building-* >/dev/null 2>&1; do sleep 0.05; i=$((i + 1)); done
kill -${signal} ${whom}
wait $pid
echo exit=$?
ls -a '${interrupted_net}' '${interrupted_net}/town'")
  set_tests_properties(cli.network_interrupted_${signal} PROPERTIES LABELS "cli;sumo" RUN_SERIAL TRUE TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "interrupted: nothing was built.*exit=130.*old.txt"
                       FAIL_REGULAR_EXPRESSION "building-|Traceback|layout.json")
endforeach()

# Class 5 (in part): a layout capacity is a whole number of spaces in range; 250.7 or 2^32 + 1 were taken
# as 250 and 1.
set(fractional "${ERGOPARK_CLI_OUT}/fractional_capacity")
file(REMOVE_RECURSE "${fractional}")
file(COPY "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" DESTINATION "${fractional}/scenarios")
file(COPY "${PROJECT_SOURCE_DIR}/networks/small" "${PROJECT_SOURCE_DIR}/networks/vtypes.add.xml"
     DESTINATION "${fractional}/networks")
file(READ "${fractional}/networks/small/layout.json" layout)
string(REPLACE "\"pa_s1\": 250" "\"pa_s1\": 250.7" layout "${layout}")
string(REPLACE "\"pa_s2\": 250" "\"pa_s2\": 4294967297" layout "${layout}")
file(WRITE "${fractional}/networks/small/layout.json" "${layout}")
ergopark_cli_test(layout_capacity_not_whole "-DARGS=check|${fractional}/scenarios/small.yaml" -DEXPECT_EXIT=2 -DSTDERR_LINES=1
                  "-DSTDERR_REGEX=capacities.pa_s1: expected a whole number from 1 to 1000000, found '250.7'. capacities.pa_s2: expected 1 to 1000000 spaces, found 4294967297")
