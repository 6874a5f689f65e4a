// Readers for Triangle's file formats (.node, .poly, .ele, .edge, .neigh), as documented at
// https://www.cs.cmu.edu/~quake/triangle.html.
//
// The text rules, shared by every format:
//  - '#' starts a comment that runs to the end of the line, anywhere; lines that are blank after
//    removing the comment are skipped; fields are separated by spaces and tabs; lines end with LF
//    or CRLF.
//  - Real fields are what strtod reads in the C locale: decimal (1, -2.5, .5, 1e-300), hexadecimal
//    (0x1p-3) and an optional sign, correctly rounded (parsed with std::from_chars); values that
//    underflow become the correctly rounded subnormal or zero. NaN, infinities and values that
//    overflow a double are rejected.
//  - Integer fields (counts, numbers, indices, markers) are decimal integers with an optional sign.
//  - Fields after the last one a line needs are ignored, as Triangle ignores them; so is anything
//    after the last section a file needs.
//  - Header lines may leave out trailing fields, as with Triangle: a .node header "<n>" means
//    "<n> 2 0 0", a segment header "<n>" means no markers. On a data line every field the header
//    announces is required (Triangle would silently use 0 for a missing attribute or marker).
//  - Vertices are numbered consecutively from 0 or 1: the first vertex's number decides, every later
//    one must follow. Segment, edge and triangle endpoints use that numbering and are returned
//    0-based. The leading numbers of segments, holes, regions, triangles and edges must be integers
//    but are otherwise ignored, as Triangle ignores them.
//
// Every error is a gq::InputError(source, line, item, message): the 1-based line (0 for a file that
// cannot be opened), an item such as "header", "vertex 17", "segment 3", "hole 1", "region 2",
// "segment header", and a message that says what is wrong. Counts are checked against what the rest
// of the text could hold before anything is reserved, so a lying header costs no memory. No other
// exception escapes (std::bad_alloc aside).
#pragma once

#include <gq/io/mesh_data.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace gq::io {

/// Parses the text of a .node file: header `<#vertices> <dimension = 2> <#attributes> <#markers 0|1>`,
/// then one line per vertex, `<vertex #> <x> <y> [attributes...] [marker]`.
/// Pre: none (any bytes). `source` names the text in error messages.
/// Post: a PlanarInput with points, attributes, markers, first_index and point_lines (no segments,
/// holes or regions); source and points_source are `source`. Throws gq::InputError.
PlanarInput parse_node(std::string_view text, const std::string& source);

/// Supplies the vertices of a .poly file that lists zero vertices: returns the parsed .node file.
using NodeLoader = std::function<PlanarInput()>;

/// Parses the text of a .poly file: a vertex section as in .node; a segment header
/// `<#segments> <#markers 0|1>` and lines `<segment #> <endpoint> <endpoint> [marker]`; a hole header
/// `<#holes>` and lines `<hole #> <x> <y>`; and optionally a region header `<#regions>` and lines
/// `<region #> <x> <y> <attribute> <maximum area>` (the region section may be absent).
/// When the vertex count is 0 the vertices come from `load_node` (if it is empty, there are none):
/// its points, attributes, markers, first_index, point_lines and points_source are taken, and the
/// segments refer to its numbering.
/// Pre: none. Post: the invariants of PlanarInput hold. Throws gq::InputError (and whatever
/// load_node throws).
PlanarInput parse_poly(std::string_view text, const std::string& source, const NodeLoader& load_node = {});

/// Parses the text of an .ele file: header `<#triangles> <nodes per triangle: 3 or 6> <#attributes>`,
/// lines `<triangle #> <node> <node> <node> [3 more nodes] [attributes...]`, nodes numbered from
/// `first_index` (0 or 1) and < first_index + vertex_count.
/// Pre: first_index is 0 or 1 (else gq::Error). Post: the invariants of ElementList hold.
/// Throws gq::InputError.
ElementList parse_ele(std::string_view text, const std::string& source, std::size_t vertex_count, int first_index);

/// Parses the text of an .edge file: header `<#edges> <#markers 0|1>`, lines
/// `<edge #> <endpoint> <endpoint> [marker]`, endpoints numbered from first_index.
/// Pre: first_index is 0 or 1 (else gq::Error). Post: the invariants of EdgeList hold.
/// Throws gq::InputError (also for Voronoi edges, whose second endpoint is -1).
EdgeList parse_edge(std::string_view text, const std::string& source, std::size_t vertex_count, int first_index);

/// Parses the text of a .neigh file: header `<#triangles> <neighbours per triangle = 3>`, lines
/// `<triangle #> <neighbor> <neighbor> <neighbor>`, each a triangle number from first_index or -1
/// for none. Pre: first_index is 0 or 1 (else gq::Error). Post: the invariants of NeighborList hold.
/// Throws gq::InputError.
NeighborList parse_neigh(std::string_view text, const std::string& source, std::size_t triangle_count,
                         int first_index);

/// Reads the .node file at `path` (one read, then parse_node). Throws gq::InputError naming `path`,
/// with line 0 when the file cannot be opened or read.
PlanarInput read_node(const std::string& path);

/// Reads the .poly file at `path`; when it lists zero vertices, reads them from the .node file of the
/// same base name (`path` without a trailing ".poly", plus ".node"), as Triangle does.
/// Throws gq::InputError naming the file at fault.
PlanarInput read_poly(const std::string& path);

/// Reads the .ele file at `path`; see parse_ele. Throws gq::InputError.
ElementList read_ele(const std::string& path, std::size_t vertex_count, int first_index);

/// Reads the .edge file at `path`; see parse_edge. Throws gq::InputError.
EdgeList read_edge(const std::string& path, std::size_t vertex_count, int first_index);

/// Reads the .neigh file at `path`; see parse_neigh. Throws gq::InputError.
NeighborList read_neigh(const std::string& path, std::size_t triangle_count, int first_index);

/// The .node file that read_poly loads for the .poly file at `poly_path`: `poly_path` without a
/// trailing ".poly", plus ".node".
std::string node_path_for_poly(const std::string& poly_path);

}  // namespace gq::io
