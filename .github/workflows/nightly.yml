# Nightly parameter sweeps with the regression gate (see docs/tutorials/nightly.md).
name: nightly
on:
  schedule:
    - cron: "30 2 * * *"
  workflow_dispatch:
jobs:
  nightly:
    runs-on: ubuntu-latest
    timeout-minutes: 240
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0          # the summary names the commit range since the baseline
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Nightly sweep
        run: make nightly
      - name: Keep the summaries
        if: always()              # a regression (exit 1) is exactly when they are wanted
        uses: actions/upload-artifact@v4
        with:
          name: nightly-summary
          path: results/nightly/
