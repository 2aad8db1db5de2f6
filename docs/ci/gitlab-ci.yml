# A GitLab CI pipeline that checks a golden suite in 3 shards and merges their results into one
# report and one JUnit file (docs/goldens.md, "Sharded checks"). Copy it to .gitlab-ci.yml;
# ctest -R docs.ci_examples parses it and checks its mmm commands.
stages: [check, merge]
default:
  image: debian:12
  before_script:
    - bash tools/install-deps.sh && cmake --preset release && cmake --build --preset release --target mmm
golden-check:
  stage: check
  parallel:
    matrix:
      - SHARD: ["1", "2", "3"]
  script:
    - build/release/bin/mmm golden check --shard "$SHARD/3" --report-dir "results/shard-$SHARD" --junit "results/shard-$SHARD/junit.xml"
  artifacts:
    when: always
    paths: [results/]
    reports:
      junit: results/shard-*/junit.xml
golden-merge:
  stage: merge
  when: always
  needs: [golden-check]
  script:
    - build/release/bin/mmm golden merge results/shard-1 results/shard-2 results/shard-3 -o golden-report
  artifacts:
    when: always
    expose_as: golden report
    paths: [golden-report/]
    reports:
      junit: golden-report/junit.xml
