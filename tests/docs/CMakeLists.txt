# Checks of the docs and comments themselves (tracked files, git ls-files):
#   docs.gl_citations     every "§N.N", GL 1.5 equation and table cited is GL 1.5's
#                         (docs/gl15-sections.txt, read from the GL 1.5 specification)
#   docs.no_machine_words no tracker numbers, work-session words or one machine's paths
#   docs.md_links         every relative Markdown link and backticked repository path exists
#   docs.no_hand_figures  no timing, throughput, speed-up or memory peak copied by hand: they live
#                         in the results files the benchmark scripts write
#   docs.ci_examples      docs/ci/'s workflow files parse and call mmm commands that exist
#   docs.figures          docs/figures/ and the listings of docs/walkthrough.md are what mmm
#                         draws and prints now (tools/docs_figures.py)
# Each has a fixture with the mistakes it must find: the *_catch* tests run the check on it,
# once inverted (WILL_FAIL: it must exit 1) and once matching the FILE:LINE it must name.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Git REQUIRED)

# docs/ci/'s GitHub Actions and GitLab CI examples parse as YAML (PyYAML, Debian's python3-yaml)
# and run mmm commands and flags that exist.
add_test(NAME docs.ci_examples
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_ci_examples.py $<TARGET_FILE:mmm> ${PROJECT_SOURCE_DIR})
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

add_test(NAME docs.gl_citations
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_gl_citations.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.gl_citations_catch_a_wrong_number
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_gl_citations.py ${PROJECT_SOURCE_DIR}
          ${fixtures}/wrong_gl_citation.md)
set_tests_properties(docs.gl_citations_catch_a_wrong_number PROPERTIES WILL_FAIL TRUE)
add_test(NAME docs.gl_citations_name_the_line
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_gl_citations.py ${PROJECT_SOURCE_DIR}
          ${fixtures}/wrong_gl_citation.md)
set_tests_properties(docs.gl_citations_name_the_line PROPERTIES PASS_REGULAR_EXPRESSION
  "wrong_gl_citation.md:3: error: §4.1.5 .*:3: error: §2.10 .*:3: error: equation 3.9 .*:4: error: §3.8.16 .*:4: error: 'GL 1.4 §'.*5 bad GL citation")

add_test(NAME docs.no_machine_words
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_machine_words.py ${PROJECT_SOURCE_DIR})
# The fixture of machine words is written at test time (check_no_machine_words.py
# --write-fixture), so that the tree holds none of them.
set(machine_words ${CMAKE_CURRENT_BINARY_DIR}/machine_words.md)
add_test(NAME docs.no_machine_words_fixture
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_machine_words.py --write-fixture ${machine_words})
set_tests_properties(docs.no_machine_words_fixture PROPERTIES FIXTURES_SETUP machine_words)
add_test(NAME docs.no_machine_words_catch_them
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_machine_words.py ${PROJECT_SOURCE_DIR}
          ${machine_words})
set_tests_properties(docs.no_machine_words_catch_them PROPERTIES WILL_FAIL TRUE)
add_test(NAME docs.no_machine_words_name_the_line
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_machine_words.py ${PROJECT_SOURCE_DIR}
          ${machine_words})
# Line 3's five mistakes, in order (two tracker numbers, a "see #N", a session, a path), and
# nothing on line 5, the other projects' trackers.
set_tests_properties(docs.no_machine_words_name_the_line PROPERTIES PASS_REGULAR_EXPRESSION
  "machine_words.md:3: error: a tracker number: '[a-z]+ 5'.*:3: error: a tracker number: '[a-z]+ 8'.*:3: error: a tracker number: 'see #[0-9]+'.*:3: error: a work-session word: '[a-z]+ 8'.*:3: error: a path of one machine: '/[a-z]+/shared/models.'.*5 line")
set_tests_properties(docs.no_machine_words_catch_them docs.no_machine_words_name_the_line PROPERTIES
  FIXTURES_REQUIRED machine_words)

add_test(NAME docs.md_links
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_md_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.md_links_catch_broken_ones
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_md_links.py ${PROJECT_SOURCE_DIR}
          ${fixtures}/broken_links.md)
set_tests_properties(docs.md_links_catch_broken_ones PROPERTIES WILL_FAIL TRUE)
add_test(NAME docs.md_links_name_the_line
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_md_links.py ${PROJECT_SOURCE_DIR}
          ${fixtures}/broken_links.md)
set_tests_properties(docs.md_links_name_the_line PROPERTIES PASS_REGULAR_EXPRESSION
  "broken_links.md:3: error: '../../../loaders/SCENE.md' names no file.*broken_links.md:4: error: 'loaders/src/scene_json.cpp' names no file.*2 broken link\\(s\\) of 3 ")

# docs.no_hand_figures: no timing, throughput, speed-up or memory peak copied by hand into the
# docs, public headers or benchmark sources: measured figures live in the results files the
# benchmark scripts write (tools/bench/micro.sh, edges.sh, ...), which the docs link.
add_test(NAME docs.no_hand_figures
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_hand_figures.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.no_hand_figures_catch_them
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_hand_figures.py ${PROJECT_SOURCE_DIR}
          ${fixtures}/hand_figures.md)
set_tests_properties(docs.no_hand_figures_catch_them PROPERTIES WILL_FAIL TRUE)
# Line 3's five figures and line 4's three, in order, and nothing on line 5 (goals, limits,
# products of sizes).
add_test(NAME docs.no_hand_figures_name_the_line
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_hand_figures.py ${PROJECT_SOURCE_DIR}
          ${fixtures}/hand_figures.md)
set_tests_properties(docs.no_hand_figures_name_the_line PROPERTIES PASS_REGULAR_EXPRESSION
  "hand_figures.md:3: error: a timing, '42 ms'.*:3: error: a timing, '0.693 s'.*:3: error: a throughput, '544 MiB/s'.*:3: error: a speed-up, '5.31×'.*:3: error: a memory peak, '223 MiB'.*:4: error: a timing, '0.65 ns'.*:4: error: a speed-up, '2x faster'.*:4: error: a speed-up, '5 % less'.*\n8 hand-copied figure")

# docs.figures: every picture in docs/figures/ and every trace listing in docs/walkthrough.md
# is what mmm draws and prints now, byte for byte (rendered again into the build folder; the
# message says how to regenerate: `cmake --build build/release --target docs-figures`).
add_test(NAME docs.figures
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/docs_figures.py --mmm $<TARGET_FILE:mmm>
          --check ${CMAKE_CURRENT_BINARY_DIR}/figures)
# ... and it fails when a figure is stale: a copy of docs/figures with one picture swapped for
# another must be named, with the command that regenerates it.
set(stale_figures ${CMAKE_CURRENT_BINARY_DIR}/stale_figures)
add_test(NAME docs.figures_stale_copy
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/docs/figures ${stale_figures})
add_test(NAME docs.figures_stale_swap
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/docs/figures/fill_rule.png ${stale_figures}/morph_strip.png)
set_tests_properties(docs.figures_stale_copy PROPERTIES FIXTURES_SETUP stale_figures_copied)
set_tests_properties(docs.figures_stale_swap PROPERTIES FIXTURES_REQUIRED stale_figures_copied FIXTURES_SETUP stale_figures)
add_test(NAME docs.figures_catch_a_stale_one
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/docs_figures.py --mmm $<TARGET_FILE:mmm>
          --check ${CMAKE_CURRENT_BINARY_DIR}/figures_against_stale --figures ${stale_figures})
set_tests_properties(docs.figures_catch_a_stale_one PROPERTIES FIXTURES_REQUIRED stale_figures
  PASS_REGULAR_EXPRESSION "docs/figures/morph_strip.png: error: differs from what mmm draws now .*regenerate with `cmake --build build/release --target docs-figures`.*: 1 differ")
