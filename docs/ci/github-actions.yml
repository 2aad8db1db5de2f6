# A GitHub Actions workflow that checks a golden suite in 3 shards and merges their results
# into one report and one JUnit file (docs/goldens.md, "Sharded checks"). Copy it to
# .github/workflows/golden.yml; ctest -R docs.ci_examples parses it and checks its mmm commands.
name: golden
on: [push, pull_request]
jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3]
    steps:
      - uses: actions/checkout@v4
      - run: bash tools/install-deps.sh && cmake --preset release && cmake --build --preset release --target mmm
      - name: check shard ${{ matrix.shard }} of 3
        run: >
          build/release/bin/mmm golden check --shard ${{ matrix.shard }}/3
          --report-dir results/shard-${{ matrix.shard }}
          --junit results/shard-${{ matrix.shard }}/junit.xml
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: golden-shard-${{ matrix.shard }}
          path: results/shard-${{ matrix.shard }}
  merge:
    needs: check
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - run: bash tools/install-deps.sh && cmake --preset release && cmake --build --preset release --target mmm
      - uses: actions/download-artifact@v4
        with:
          pattern: golden-shard-*
          path: results
      - name: merge the shards
        run: build/release/bin/mmm golden merge results/golden-shard-1 results/golden-shard-2 results/golden-shard-3 -o golden-report
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: golden-report
          path: golden-report
