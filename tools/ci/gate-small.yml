# Regression gate on the small SUMO scenario (docs/studies.md, "Regression gate"): every push runs `compare` on
# scenarios/small.yaml (3 runs x 6 days, ~70 s on 2 cores) and gates it against baseline/small, a compare
# result the team commits. To use it, copy this file to .github/workflows/gate-small.yml.
#
# Exit codes of `ergopark gate`: 0 equivalent (passes), 1 changed (a metric beyond its tolerance), 3
# inconclusive (more runs needed), 2 not comparable (other policies or signals: refresh the baseline).
# Refresh baseline/small when a change of the results is intended (and make the first one the same way):
# download the `gate-small` artifact of this job's run on the change (its new/ is out/new, built and run
# on CI's machine), replace baseline/small with that directory and commit it.
name: gate-small
on: push

jobs:
  gate-small:
    runs-on: ubuntu-latest
    # ergopark's platform: Debian bookworm's packages (tools/setup.sh), SUMO included.
    container: debian:bookworm
    timeout-minutes: 60
    defaults:
      run:
        shell: bash
    steps:
      - name: Tools for checkout
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Packages
        run: tools/setup.sh
      - name: Build
        run: |
          cmake --preset release
          cmake --build --preset release -j"$(nproc)" --target ergopark
      - name: Run scenarios/small.yaml
        run: build/release/src/app/ergopark compare scenarios/small.yaml --days 6 --runs 3 --out out/new -q
      - name: Gate against baseline/small
        run: |
          set +e
          build/release/src/app/ergopark gate baseline/small out/new --json out/gate.json
          code=$?
          set -e
          verdict=$(grep -o '"verdict_line": "[^"]*"' out/gate.json 2>/dev/null | cut -d'"' -f4)
          case $code in
            0) ;;
            1) echo "::error title=gate: changed::${verdict}" ;;
            3) echo "::error title=gate: inconclusive::${verdict} (rerun both with more --runs, or refresh baseline/small)" ;;
            *) echo "::error title=gate: cannot compare::see the log; refresh baseline/small if the scenario changed" ;;
          esac
          exit $code
      - name: Keep the result and the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: gate-small
          path: |
            out/new
            out/gate.json
