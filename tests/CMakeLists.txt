find_package(Catch2 REQUIRED)
include(Catch)

add_executable(psp_tests
  main.cpp
  support.cpp
  cgal_oracle.cpp
  test_numbers.cpp
  test_plucker.cpp
  test_scene_io.cpp
  test_random_scene.cpp
  test_simplex.cpp
  test_tree.cpp
  test_oracle.cpp
  test_interval.cpp
  test_cone.cpp
  test_grassmann.cpp
  test_certify.cpp
  test_arith.cpp
  test_wide_int.cpp
  test_wide_primitive.cpp
  test_visibility.cpp
  test_checker_hostile.cpp
  test_theorems.cpp
  test_query.cpp
  test_tables.cpp
  test_render.cpp
  test_visible.cpp
  test_visible_source.cpp
  test_pvs.cpp
  test_query_fuzz.cpp
  test_back_faces.cpp
  test_scene_geometry.cpp
  test_query_scenes.cpp
  test_tree_source.cpp
  # Issue 12's speed: exact tests in integers at one scale.
  test_integer_points.cpp
)
# Certified from-region answers (issue 12): psp visible --certify, psp check --visible.
target_sources(psp_tests PRIVATE test_visible_cert.cpp test_visible_cert_tamper.cpp test_visible_cuts.cpp test_visible_ties.cpp
  test_visible_witness_filter.cpp)
# Issue 13, item 5: psp check --threads N, the serial verdict.
target_sources(psp_tests PRIVATE test_check_threads.cpp)
# Issue 12: the checker's extreme rays filtered in doubles, the exact ones.
target_sources(psp_tests PRIVATE test_extreme_rays.cpp)
# Issue 12: the scene reader's fast paths (fractions, triangles), the exact results.
target_sources(psp_tests PRIVATE test_parse_fraction.cpp test_face_filter.cpp)
# psp pvs --certify DIR, psp check --pvs DIR.
target_sources(psp_tests PRIVATE test_pvs_cert.cpp test_pvs_cells_cert.cpp)
# Issue 14: the default of every --jobs.
target_sources(psp_tests PRIVATE test_cpus.cpp)
# Issue 13, item 4: subtrees on several threads, the serial tree node for node.
target_sources(psp_tests PRIVATE test_threads.cpp)
# Mesh input (issue 12): the readers, hostile files, objects, triangulation, edges.
target_sources(psp_tests PRIVATE mesh_files.cpp test_mesh_input.cpp test_mesh_scene.cpp)
find_package(ZLIB REQUIRED)  # test_render.cpp decodes the PNGs it checks
target_link_libraries(psp_tests PRIVATE psp_tools psp_cli psp_checker psp_fuzz Catch2::Catch2 CGAL::CGAL ZLIB::ZLIB)
# Our double description against cddlib's (GMP rationals). GMPRATIONAL
# changes cdd's types, so it is defined for the one file that includes cdd.
if(PSP_WITH_CDD)
  target_sources(psp_tests PRIVATE test_dd_reference.cpp)
  target_link_libraries(psp_tests PRIVATE psp_reference_cdd)
endif()
target_compile_definitions(psp_tests PRIVATE
  PSP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" PSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One CTest per test case, with a fixed seed so failures replay.
catch_discover_tests(psp_tests EXTRA_ARGS --rng-seed 20261214)

# The command line, end to end (exit codes, messages, nothing half-written).
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:psp> ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Failure paths of issue 10: uncertified facts, concurrent writers, signals,
# write errors, experiment parameters and lock, query input limits, limits.
# A certified PVS (psp pvs --certify DIR, psp check --pvs DIR): a terrain and a
# city verified, tampered objects named, shards into one DIR.
add_test(NAME cli_pvs_certificate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_pvs_cert_test.sh $<TARGET_FILE:psp>)
# Issue 13, item 4: --threads for build, check, experiment; the same files.
add_test(NAME cli_threads COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_threads_test.sh $<TARGET_FILE:psp>)
add_test(NAME cli_faults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_faults_test.sh $<TARGET_FILE:psp> ${CMAKE_CURRENT_SOURCE_DIR}/data)

target_sources(psp_tests PRIVATE test_machine_contract.cpp)
# The machine contract (issue 11): every row of the exit-code table for every
# command, `-` for standard input, the version; and every --json output
# against its schema in docs/schemas/ (Debian's python3-jsonschema).
add_test(NAME cli_contract
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract_test.sh $<TARGET_FILE:psp> $<TARGET_FILE:psp-check>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR})
add_test(NAME cli_json_schemas
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_json_test.sh $<TARGET_FILE:psp> $<TARGET_FILE:psp-check>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/docs/schemas)

# Every claim of `psp theorem` on a small budget, as the README runs it.
add_test(NAME theorem_all_small
  COMMAND psp theorem all --scenes 3 --max-n 4 --lines 100 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/theorem-output)

# A bounded differential fuzz campaign: 72 scenes of all families (about 30 s),
# exact against float builds; exits 1 on any exact-build failure (a bug), while
# float disagreements are findings written to the output directory.
add_test(NAME fuzz_campaign_bounded
  COMMAND psp fuzz --max-scenes 72 --seconds 600 --seed 1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz-findings)

# The from-region query campaign (issue 12), bounded: apertures in random
# poses, random sources, terrains and cities; known answers, witnesses by
# exact ray shooting, sampled clear segments, the skips' off-switches.
add_test(NAME query_fuzz_bounded COMMAND psp fuzz --query --max-cases 400 --seconds 300 --seed 1 --quiet)

# The adversarial campaign against the checker (issue 10), bounded: mutations
# of certified trees of every trim and scene family; exit 1 if a mutation
# that changes the tree's meaning is VERIFIED (docs/trust-base.md).
add_test(NAME checker_attack_bounded
  COMMAND psp-attack --mutations 60000 --seconds 150 --size 3 --per-tree 200 --seed 7
          --out ${CMAKE_CURRENT_BINARY_DIR}/attack-failures)

# Issue 10, scene parser / facet sets / filters / GMP allocation guard: the
# Catch2 tests, the parser probe (measures the parser alone) and two
# command-line tests.
target_sources(psp_tests PRIVATE test_scene_parser.cpp test_facet_set.cpp test_filter_rounding.cpp)
if(PSP_WITH_CDD)
  set_property(SOURCE test_facet_set.cpp APPEND PROPERTY COMPILE_DEFINITIONS PSP_HAVE_CDD_REFERENCE)
endif()
add_executable(scene_parse_probe scene_parse_probe.cpp)
target_link_libraries(scene_parse_probe PRIVATE psp_core)
add_executable(gmp_guard_probe gmp_guard_probe.cpp)
target_link_libraries(gmp_guard_probe PRIVATE psp_core)
add_test(NAME gmp_allocation_guard COMMAND gmp_guard_probe)
add_test(NAME facet_big_polygon_certified
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/big_polygon_test.sh $<TARGET_FILE:psp> $<TARGET_FILE:scene_parse_probe>)

# Issue 11: no file includes from a higher layer, the checker stands on core
# alone, and the check itself catches each kind of violation.
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})

# Issue 11: the installed package, docs/api.md's program built against it
# (CMake and pkg-config), usage requirements, add_subdirectory hygiene.
add_test(NAME install_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# docs/tables.md is exactly `psp tables --markdown` (the tables are the source).
add_test(NAME tables_doc_current
  COMMAND sh -c "$0 tables --markdown | diff -u $1 -" $<TARGET_FILE:psp> ${PROJECT_SOURCE_DIR}/docs/tables.md)

# psp render (issue 11, item 5): every picture and export kind, and the
# failure paths (exit 2, a message, nothing written).
add_test(NAME cli_render
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_test.sh $<TARGET_FILE:psp>)

# Mesh input (issue 12) on the command line: mesh-info, PLY scenes in
# build/query/render, --triangulate, --skip-degenerate, malformed files.
add_test(NAME cli_mesh COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_mesh_test.sh $<TARGET_FILE:psp>)
# Optional: real meshes from libcgal-demo's archive; skipped when it is absent.
add_test(NAME mesh_demo_meshes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_demo_test.sh $<TARGET_FILE:psp>)
set_tests_properties(mesh_demo_meshes PROPERTIES SKIP_RETURN_CODE 77)

# psp_bench's from-region sections (issue 12) end to end on small settings:
# no meshes, the 100-box city, the terrain, jobs 1 and 2 (about 15 s). They
# never fail on a slow machine; a query that errs or runs out of its generous
# budget fails this test.
add_test(NAME bench_query_sections
  COMMAND psp_bench --sections visible,pvs --city-sizes 100 --city-cells 2 --pvs-cities 100 --jobs 1,2
          --repeats 1 --budget 60 --pvs-budget 120)
set_tests_properties(bench_query_sections PROPERTIES
  FAIL_REGULAR_EXPRESSION "(ERROR|TIMEOUT) +[0-9-]|plotting failed")

# Campaigns that outgrow one machine (issue 14), label "cluster"
# (ctest -L cluster): shards merge only as complete sets of one version and
# parameters, resume after a kill, equal one process; --jobs follows the CPU
# mask; sharded fuzz campaigns merge; GNU parallel. Then Slurm for real: a
# single-node cluster started on this machine, array jobs and merge jobs
# (SKIP, 77, only when Slurm cannot start here, with the reason).
add_test(NAME cli_shards
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_shards_test.sh $<TARGET_FILE:psp> ${CMAKE_CURRENT_SOURCE_DIR}/data
          ${PROJECT_SOURCE_DIR}/scripts)
add_test(NAME slurm_array_jobs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:psp> ${CMAKE_CURRENT_SOURCE_DIR}/data
          ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_shards slurm_array_jobs PROPERTIES LABELS cluster)
set_tests_properties(slurm_array_jobs PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
