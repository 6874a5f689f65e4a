# The gqmesh command line: exit statuses and messages, checked through run_cli.cmake; and a Boost.Test
# suite for the predicate-case reader behind `gqmesh predicates`, which also checks every case of the
# bundled examples/hard-cases.txt against the mpq oracle.
set(run_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set(hard_cases ${PROJECT_SOURCE_DIR}/examples/hard-cases.txt)

# gq_cli_test(<name> EXIT <status> [ARGS <arg>...] [STDIN <file>] [STDOUT <regex>] [STDERR <regex>]
#             [QUIET])   QUIET: nothing may be written to stderr.
function(gq_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "QUIET" "EXIT;STDIN;STDOUT;STDERR" "ARGS")
  string(REPLACE ";" "|" args "${arg_ARGS}")
  set(defs "-DEXE=$<TARGET_FILE:gqmesh>" "-DARGS=${args}" "-DEXPECT_EXIT=${arg_EXIT}")
  if(DEFINED arg_STDIN)
    list(APPEND defs "-DSTDIN=${arg_STDIN}")
  endif()
  if(DEFINED arg_STDOUT)
    list(APPEND defs "-DSTDOUT_MATCHES=${arg_STDOUT}")
  endif()
  if(DEFINED arg_STDERR)
    list(APPEND defs "-DSTDERR_MATCHES=${arg_STDERR}")
  endif()
  if(arg_QUIET)
    list(APPEND defs "-DSTDERR_EMPTY=ON")
  endif()
  add_test(NAME tools.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${run_cli})
  set_tests_properties(tools.${name} PROPERTIES LABELS "unit;tools;cli" TIMEOUT 120)
endfunction()

string(REPLACE "." "[.]" version_regex "${PROJECT_VERSION}")
gq_cli_test(cli_version_prints_the_version EXIT 0 ARGS --version STDOUT "^gqmesh ${version_regex}\n$" QUIET)
gq_cli_test(cli_help_exits_0 EXIT 0 ARGS --help STDOUT "Usage:.*gqmesh predicates FILE.*Exit status" QUIET)
gq_cli_test(cli_without_arguments_prints_usage_and_exits_2 EXIT 2 STDERR "Usage:")
gq_cli_test(cli_unknown_option_exits_2 EXIT 2 ARGS --frobnicate STDERR "frobnicate")
# A bare name is a file to triangulate, as with Triangle (`triangle box` reads box.node).
gq_cli_test(cli_bare_name_reads_its_node_file EXIT 1 ARGS ${CMAKE_CURRENT_BINARY_DIR}/frobnicate STDERR "frobnicate[.]node")
gq_cli_test(cli_predicates_without_file_exits_2 EXIT 2 ARGS predicates STDERR "FILE")
# The surface circumcenter: a small triangle on the unit sphere around (0.6, 0, 0.8).
gq_cli_test(cli_circumcenter_on_a_sphere EXIT 0
            ARGS circumcenter "sphere(1)" 0.6 0 0.8 0.6008 0.0001 0.7994 0.5995 0.0008 0.8003
            STDOUT "^0[.]6[0-9]+ [0-9.e-]+ 0[.][0-9]+ [0-9.e-]+ certified\n$" QUIET)
gq_cli_test(cli_circumcenter_reports_no_root EXIT 0 ARGS circumcenter "torus(2,0.5)" 9 9 9 9.1 9 9 9 9.1 9
            STDOUT "nan nan nan inf no_root" QUIET)
gq_cli_test(cli_circumcenter_rejects_a_bad_spec EXIT 1 ARGS circumcenter "cube(1)" 0 0 0 1 0 0 0 1 0 STDERR "unknown surface 'cube'")
gq_cli_test(cli_circumcenter_rejects_a_bad_radius EXIT 1 ARGS circumcenter "sphere(-1)" 0 0 0 1 0 0 0 1 0 STDERR "radius")
gq_cli_test(cli_circumcenter_rejects_a_bad_number EXIT 1 ARGS circumcenter "sphere(1)" 0 0 0 1 0 0 0 1 x STDERR "'x' is not a finite number")
gq_cli_test(cli_circumcenter_on_an_implicit_sphere EXIT 0
            ARGS circumcenter "implicit(\"x^2 + y^2 + z^2 - 1\",-2,-2,-2,2,2,2)" 0.6 0 0.8 0.6008 0.0001 0.7994 0.5995 0.0008 0.8003
            STDOUT "^0[.]6[0-9]+ [0-9.e-]+ 0[.][0-9]+ [0-9.e-]+ certified\n$" QUIET)
gq_cli_test(cli_circumcenter_rejects_a_bad_expression EXIT 1
            ARGS circumcenter "implicit(\"x^2 + (y\",-1,-1,-1,1,1,1)" 0 0 0 1 0 0 0 1 0 STDERR "position 9")
gq_cli_test(cli_circumcenter_needs_nine_numbers EXIT 2 ARGS circumcenter "sphere(1)" 0 0 0 STDERR "nine numbers")
gq_cli_test(cli_incircle_inside EXIT 0 ARGS incircle "sphere(1)" 1 0 0 0 1 0 0 0 1 0.6 0.6 0.52915026221291817
            STDOUT "^[+]1 inside doubles 53\n$" QUIET)
gq_cli_test(cli_incircle_outside EXIT 0 ARGS incircle "sphere(1)" 1 0 0 0 1 0 0 0 1 0 0 -1
            STDOUT "^-1 outside doubles 53\n$" QUIET)
# Exactly cocircular (phi is identically 0): a tie at 1024 bits; one ulp off it, decided in MPFR.
gq_cli_test(cli_incircle_reports_a_tie EXIT 0 ARGS incircle "sphere(1)" 0.6 0 0.8 0.8 0 0.6 0 0.6 0.8 0.6 0.8 0
            STDOUT "^[+]0 on tie 1024\n$" QUIET)
gq_cli_test(cli_incircle_decides_near_ties_in_mpfr EXIT 0
            ARGS incircle "sphere(1)" 0.6 0 0.8 0.8 0 0.6 0 0.6 0.8 0.6 0.80000000000000016 0
            STDOUT "^[+-]1 (inside|outside) mpfr (128|256|512|1024)\n$" QUIET)
gq_cli_test(cli_incircle_without_a_center EXIT 0 ARGS incircle "sphere(1)" 5 5 5 5.1 5 5 5 5.1 5 5 5 5.1
            STDOUT "^[+]0 undecided no_center 53 no_root\n$" QUIET)
gq_cli_test(cli_incircle_needs_twelve_numbers EXIT 2 ARGS incircle "sphere(1)" 0 0 0 STDERR "twelve numbers")
gq_cli_test(cli_circumcenter_rejects_a_degenerate_triangle EXIT 1 ARGS circumcenter "sphere(1)" 0 0 0 1 1 1 2 2 2 STDERR "degenerate")

# The surface mesher (Chew's Algorithm B) on closed surfaces; the meshes themselves are checked by
# the mesher's tests (tests/mesher/surface_refine_test.cpp).
gq_cli_test(cli_surface_sphere_writes_an_obj EXIT 0 ARGS surface "sphere(1)" --size 0.2 -o ${CMAKE_CURRENT_BINARY_DIR}/sphere.obj
            STDOUT "^sphere[(]1[)]: [0-9]+ vertices, [0-9]+ triangles; smallest angle 3[0-9.]+ degrees; written to .*sphere[.]obj\n$" QUIET)
gq_cli_test(cli_surface_verbose_torus EXIT 0 ARGS surface "torus(1,0.3)" --size 0.1 --angle 32 -V
            STDOUT "smallest angle 3[2-9].*proven angle bound 3[0-9.]+ degrees.*largest distance to the surface.*angle histogram" QUIET)
gq_cli_test(cli_surface_implicit_genus_2 EXIT 0
            ARGS surface "implicit(\"(x*(x-1)^2*(x-2)+y^2)^2+z^2-0.03\",-0.3,-0.8,-0.3,2.3,0.8,0.3)" --size 0.1 --distance 0.01
            STDOUT "triangles; smallest angle 3[0-9.]+ degrees\n$" QUIET)
gq_cli_test(cli_surface_refuses_a_cap_for_now EXIT 1 ARGS surface "cap(1,1)" STDERR "does not mesh boundaries yet")
gq_cli_test(cli_surface_rejects_a_bad_spec EXIT 1 ARGS surface "cube(1)" STDERR "unknown surface 'cube'")
gq_cli_test(cli_surface_rejects_a_bad_angle EXIT 1 ARGS surface "sphere(1)" --angle 40 STDERR "34")
gq_cli_test(cli_surface_rejects_a_bad_size EXIT 1 ARGS surface "sphere(1)" --size -1 STDERR "positive")
gq_cli_test(cli_surface_rejects_a_size_it_cannot_resolve EXIT 1 ARGS surface "sphere(1)" --size 1e-15 STDERR "resolve")
gq_cli_test(cli_surface_rejects_a_bad_file EXIT 1 ARGS surface "sphere(1)" -o out.stl STDERR "[.]obj")
gq_cli_test(cli_surface_rejects_an_unknown_option EXIT 2 ARGS surface "sphere(1)" --frobnicate STDERR "frobnicate")
gq_cli_test(cli_surface_needs_a_spec EXIT 2 ARGS surface STDERR "SPEC")

gq_cli_test(cli_predicates_on_hard_cases_exits_0 EXIT 0 ARGS predicates ${hard_cases}
            STDOUT "\n[0-9]+ cases; the plain double determinant gets [0-9]+ of them wrong\n$" QUIET)
# One line per case: line number, predicate, exact sign (signs plain from the geometry).
set(obvious_output "^ +2 orient2d +exact [+]1[^\n]*\n +3 orient2d +exact -1[^\n]*\n +4 orient2d +exact [+]0[^\n]*\n\
 +5 incircle +exact [+]1[^\n]*\n +6 incircle +exact -1[^\n]*\n +7 orient3d +exact [+]1[^\n]*\n\
 +8 insphere +exact [+]1[^\n]*\n7 cases")
gq_cli_test(cli_predicates_prints_the_exact_signs EXIT 0 ARGS predicates ${inputs}/obvious_signs.txt
            STDOUT "${obvious_output}" QUIET)
gq_cli_test(cli_predicates_reads_standard_input EXIT 0 ARGS predicates - STDIN ${inputs}/obvious_signs.txt
            STDOUT "${obvious_output}" QUIET)
gq_cli_test(cli_predicates_accepts_an_empty_file EXIT 0 ARGS predicates ${inputs}/empty.txt
            STDOUT "^0 cases" QUIET)
gq_cli_test(cli_predicates_accepts_a_file_of_comments EXIT 0 ARGS predicates ${inputs}/comments_only.txt
            STDOUT "^0 cases" QUIET)

# Bad input: exit status 1 and one message naming the file and the line.
gq_cli_test(cli_predicates_rejects_a_nan_coordinate EXIT 1 ARGS predicates ${inputs}/nan_coordinate.txt
            STDERR "nan_coordinate[.]txt:3: .*finite")
gq_cli_test(cli_predicates_rejects_an_infinite_coordinate EXIT 1 ARGS predicates ${inputs}/inf_coordinate.txt
            STDERR "inf_coordinate[.]txt:4: .*finite")
gq_cli_test(cli_predicates_rejects_too_few_coordinates EXIT 1 ARGS predicates ${inputs}/too_few_coordinates.txt
            STDERR "too_few_coordinates[.]txt:1: .*12")
gq_cli_test(cli_predicates_rejects_too_many_coordinates EXIT 1 ARGS predicates ${inputs}/too_many_coordinates.txt
            STDERR "too_many_coordinates[.]txt:1: .*6")
gq_cli_test(cli_predicates_rejects_an_unknown_predicate EXIT 1 ARGS predicates ${inputs}/unknown_predicate.txt
            STDERR "unknown_predicate[.]txt:2: .*orient4d")
gq_cli_test(cli_predicates_rejects_a_malformed_number EXIT 1 ARGS predicates ${inputs}/malformed_number.txt
            STDERR "malformed_number[.]txt:1: .*0[.]2[.]5")
gq_cli_test(cli_predicates_rejects_an_overflowing_number EXIT 1 ARGS predicates ${inputs}/overflowing_number.txt
            STDERR "overflowing_number[.]txt:2: .*1e400")
gq_cli_test(cli_predicates_rejects_a_missing_file EXIT 1 ARGS predicates ${CMAKE_CURRENT_BINARY_DIR}/no-such-file.txt
            STDERR "no-such-file[.]txt")

# The reader and the sign functions of `gqmesh predicates`, linked from the tool's own source.
add_executable(test_tools test_predicate_cases.cpp test_size_function.cpp ${PROJECT_SOURCE_DIR}/tools/predicate_cases.cpp
               ${PROJECT_SOURCE_DIR}/tools/size_function.cpp)
target_include_directories(test_tools PRIVATE ${PROJECT_SOURCE_DIR}/tools ${CMAKE_CURRENT_SOURCE_DIR}/../predicates)
target_link_libraries(test_tools PRIVATE gq::mesher gq::io gq_test_support Boost::unit_test_framework)
target_compile_definitions(test_tools PRIVATE BOOST_TEST_DYN_LINK GQ_HARD_CASES_FILE="${hard_cases}")
gq_target_options(test_tools)
foreach(suite hard_cases_file predicate_case_reader case_signs size_functions)
  add_test(NAME tools.${suite} COMMAND test_tools --run_test=${suite} --log_level=message)
  set_tests_properties(tools.${suite} PROPERTIES LABELS "unit;tools" TIMEOUT 300)
endforeach()

add_subdirectory(io)

# Reads back what gqmesh -p wrote and checks it with GMP rationals (see the source).
add_executable(check_written_mesh check_written_mesh.cpp)
target_link_libraries(check_written_mesh PRIVATE gq::io GMP::gmpxx)
gq_target_options(check_written_mesh)

# Writes a big test point set (see the source).
add_executable(write_test_points write_test_points.cpp)
gq_target_options(write_test_points)

# Meshing from files: gq_mesh_test(<name> EXIT <status> INPUTS <file>... ARGS <arg>... [EXPECT <file>...]
#   [ABSENT <file>...] [STDERR <regex>] [STDOUT <regex>] [FILE_MATCHES <file>=<regex>] [TWICE]
#   [VERIFY <base>]: check_written_mesh <first input> <base> after the run)
#   [GENERATE <file> <n>]: write_test_points <file> <n> first; <file> is then the first input)
#   [VERIFY_OPTIONS <opt>...]: more arguments for check_written_mesh)
set(run_mesh ${CMAKE_CURRENT_SOURCE_DIR}/run_mesh.cmake)
set(mesh_inputs ${inputs}/mesh)
function(gq_mesh_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "TWICE" "EXIT;STDERR;STDOUT;FILE_MATCHES;VERIFY" "INPUTS;ARGS;EXPECT;ABSENT;GENERATE;VERIFY_OPTIONS")
  list(GET arg_INPUTS 0 first_input)
  get_filename_component(first_input "${first_input}" NAME)
  if(arg_GENERATE)
    list(GET arg_GENERATE 0 first_input)
  endif()
  list(TRANSFORM arg_INPUTS PREPEND "${mesh_inputs}/")
  string(REPLACE ";" "|" inputs_arg "${arg_INPUTS}")
  string(REPLACE ";" "|" args "${arg_ARGS}")
  string(REPLACE ";" "|" expect "${arg_EXPECT}")
  string(REPLACE ";" "|" absent "${arg_ABSENT}")
  set(defs "-DEXE=$<TARGET_FILE:gqmesh>" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mesh/${name}" "-DINPUTS=${inputs_arg}"
           "-DARGS=${args}" "-DEXPECT_EXIT=${arg_EXIT}" "-DEXPECT_FILES=${expect}" "-DNO_FILES=${absent}")
  foreach(opt STDERR STDOUT)
    if(DEFINED arg_${opt})
      list(APPEND defs "-D${opt}_MATCHES=${arg_${opt}}")
    endif()
  endforeach()
  if(DEFINED arg_FILE_MATCHES)
    list(APPEND defs "-DFILE_MATCHES=${arg_FILE_MATCHES}")
  endif()
  if(arg_TWICE)
    list(APPEND defs "-DTWICE=ON")
  endif()
  if(arg_GENERATE)
    string(REPLACE ";" "|" generate "${arg_GENERATE}")
    list(APPEND defs "-DGENERATE=$<TARGET_FILE:write_test_points>|${generate}")
  endif()
  if(DEFINED arg_VERIFY)
    string(REPLACE ";" "|" verify_options "${arg_VERIFY_OPTIONS}")
    set(verify "$<TARGET_FILE:check_written_mesh>|@DIR@/${first_input}|@DIR@/${arg_VERIFY}")
    if(verify_options)
      string(APPEND verify "|${verify_options}")
    endif()
    list(APPEND defs "-DVERIFY=${verify}")
  endif()
  add_test(NAME tools.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${run_mesh})
  set_tests_properties(tools.${name} PROPERTIES LABELS "unit;tools;cli" TIMEOUT 120)
endfunction()

gq_mesh_test(mesh_poly_with_hole_writes_triangle_files EXIT 0 INPUTS square_with_hole.poly
             ARGS -pQ --check square_with_hole.poly
             EXPECT square_with_hole.1.node square_with_hole.1.ele square_with_hole.1.poly TWICE
             FILE_MATCHES "square_with_hole.1.ele=^8 3 0\n")
gq_mesh_test(mesh_poly_extension_implies_p EXIT 0 INPUTS square_with_hole.poly ARGS -Q square_with_hole.poly
             EXPECT square_with_hole.1.poly)
gq_mesh_test(mesh_node_triangulates_points_and_keeps_duplicates EXIT 0 INPUTS points.node
             ARGS -Qen --check points
             EXPECT points.1.node points.1.ele points.1.edge points.1.neigh ABSENT points.1.poly TWICE
             FILE_MATCHES "points.1.node=^12 2 1 1\n1 0 0 10 [01]\n")
gq_mesh_test(mesh_zero_based_and_no_iteration_number EXIT 0 INPUTS points.node ARGS -QzI -N points.node
             EXPECT points.ele ABSENT points.1.ele FILE_MATCHES "points.ele=\n0 ")
gq_mesh_test(mesh_crossing_segments_are_split EXIT 0 INPUTS crossing.poly ARGS -pcV --check crossing.poly
             EXPECT crossing.1.node crossing.1.ele crossing.1.poly STDOUT "Segment crossings inserted: 1"
             FILE_MATCHES "crossing.1.node=^7 2 0 1\n")
gq_mesh_test(mesh_concurrent_segments_are_written_valid EXIT 0 INPUTS concurrent.poly ARGS -pcV --check concurrent.poly
             EXPECT concurrent.1.node concurrent.1.ele concurrent.1.poly TWICE VERIFY concurrent.1
             STDOUT "Segment crossings inserted: 1989 [(]exact")
# A point set big enough for its .node to be written while it is triangulated (from 65,536 points),
# and a small one written after: both read back and checked (markers, nothing lost, orientation).
gq_mesh_test(mesh_big_point_set_is_written_valid EXIT 0 INPUTS points.node GENERATE big.node 70000
             ARGS -Q --check big.node EXPECT big.1.node big.1.ele TWICE VERIFY big.1)
gq_mesh_test(mesh_small_point_set_is_written_valid EXIT 0 INPUTS points.node GENERATE small.node 5000
             ARGS -Q --check small.node EXPECT small.1.node small.1.ele VERIFY small.1)
gq_mesh_test(mesh_point_set_marks_the_hull EXIT 0 INPUTS points.node ARGS -Q points.node
             EXPECT points.1.node VERIFY points.1)
gq_mesh_test(mesh_crossing_segments_are_written_valid EXIT 0 INPUTS crossing.poly ARGS -pcQ crossing.poly
             EXPECT crossing.1.node VERIFY crossing.1)
gq_mesh_test(mesh_poly_with_zero_vertices_reads_the_node_file EXIT 0 INPUTS zero_vertices.poly zero_vertices.node
             ARGS -pQ zero_vertices.poly EXPECT zero_vertices.1.ele FILE_MATCHES "zero_vertices.1.ele=^1 3 0\n")
gq_mesh_test(mesh_other_formats EXIT 0 INPUTS square_with_hole.poly
             ARGS -pQ --svg @DIR@/m.svg --vtk @DIR@/m.vtk --msh @DIR@/m.msh --obj @DIR@/m.obj square_with_hole.poly
             EXPECT m.svg m.vtk m.msh m.obj)
gq_mesh_test(mesh_collinear_points_give_no_triangle EXIT 0 INPUTS collinear.node ARGS -Q collinear.node
             EXPECT collinear.1.node collinear.1.ele STDERR "collinear" FILE_MATCHES "collinear.1.ele=^0 3 0\n")
# Quality meshing (-q, -a, -S): the written mesh read back and checked exactly.
gq_mesh_test(mesh_quality_30_degrees EXIT 0 INPUTS square_with_hole.poly ARGS -pq30V --check square_with_hole.poly
             EXPECT square_with_hole.1.node square_with_hole.1.ele square_with_hole.1.poly TWICE
             STDOUT "Angle histogram" VERIFY square_with_hole.1 VERIFY_OPTIONS --min-angle 30)
gq_mesh_test(mesh_quality_with_an_area_bound EXIT 0 INPUTS square_with_hole.poly ARGS -pq -a0.01 -Q --check square_with_hole.poly
             EXPECT square_with_hole.1.ele VERIFY square_with_hole.1 VERIFY_OPTIONS --min-angle 30 --max-area 0.01)
gq_mesh_test(mesh_quality_of_a_point_set EXIT 0 INPUTS points.node ARGS -q -Q --check points.node
             EXPECT points.1.node points.1.ele VERIFY points.1 VERIFY_OPTIONS --min-angle 30)
gq_mesh_test(mesh_quality_with_crossings EXIT 0 INPUTS crossing.poly ARGS -pq -Q --check crossing.poly
             EXPECT crossing.1.ele VERIFY crossing.1)
gq_mesh_test(mesh_quality_budget_warns EXIT 0 INPUTS square_with_hole.poly ARGS -pqa0.0001S10 -Q square_with_hole.poly
             EXPECT square_with_hole.1.ele STDERR "left below the bounds [(][0-9]+ by the Steiner point budget")
gq_mesh_test(mesh_quality_with_a_size_expression EXIT 0 INPUTS square_with_hole.poly
             ARGS -pq -Q --check -u "0.05 + 0.1 * hypot(x - 2, y - 2)" square_with_hole.poly
             EXPECT square_with_hole.1.ele VERIFY square_with_hole.1 VERIFY_OPTIONS --min-angle 30)
gq_mesh_test(mesh_quality_interpolates_vertex_attributes EXIT 0 INPUTS linear_attributes.poly
             ARGS -pq -a0.05 -Q --check linear_attributes.poly EXPECT linear_attributes.1.node
             VERIFY linear_attributes.1 VERIFY_OPTIONS --min-angle 30 --linear-attributes)
gq_mesh_test(mesh_quality_off_centers_and_coarsening EXIT 0 INPUTS square_with_hole.poly
             ARGS -pq30V --offcenters --coarsen --check square_with_hole.poly EXPECT square_with_hole.1.ele
             STDOUT "Angle histogram" VERIFY square_with_hole.1 VERIFY_OPTIONS --min-angle 30)
gq_mesh_test(mesh_quality_34_degrees EXIT 0 INPUTS square_with_hole.poly ARGS -pq34 -Q --check square_with_hole.poly
             EXPECT square_with_hole.1.ele VERIFY square_with_hole.1 VERIFY_OPTIONS --min-angle 30)
gq_mesh_test(mesh_quality_rejects_a_bad_size_expression EXIT 1 INPUTS square_with_hole.poly
             ARGS -pq -u "0.05 + (x" square_with_hole.poly STDERR "position" ABSENT square_with_hole.1.node)
gq_mesh_test(mesh_quality_rejects_a_bad_angle EXIT 2 INPUTS square_with_hole.poly ARGS -pq40 square_with_hole.poly
             STDERR "-q takes an angle" ABSENT square_with_hole.1.node)

# Bad input: exit 1, the file and line named, no output left behind.
gq_mesh_test(mesh_rejects_a_nan_coordinate EXIT 1 INPUTS nan_coordinate.node ARGS nan_coordinate.node
             STDERR "nan_coordinate[.]node:3:" ABSENT nan_coordinate.1.node nan_coordinate.1.ele)
gq_mesh_test(mesh_rejects_a_truncated_file EXIT 1 INPUTS truncated.node ARGS truncated.node
             STDERR "truncated[.]node" ABSENT truncated.1.node truncated.1.ele)
gq_mesh_test(mesh_rejects_a_malformed_number EXIT 1 INPUTS malformed.node ARGS malformed.node
             STDERR "malformed[.]node:3:" ABSENT malformed.1.node)
gq_mesh_test(mesh_rejects_an_index_out_of_range EXIT 1 INPUTS bad_index.poly ARGS -p bad_index.poly
             STDERR "bad_index[.]poly:7:" ABSENT bad_index.1.node bad_index.1.ele)
gq_mesh_test(mesh_rejects_an_empty_file EXIT 1 INPUTS empty.node ARGS empty.node STDERR "empty[.]node"
             ABSENT empty.1.node)
gq_mesh_test(mesh_rejects_a_missing_file EXIT 1 INPUTS empty.node ARGS no_such_file.node STDERR "no_such_file[.]node"
             ABSENT no_such_file.1.node)
gq_mesh_test(mesh_unsupported_switch_exits_2 EXIT 2 INPUTS points.node ARGS -r points.node STDERR "-r"
             ABSENT points.1.node)
