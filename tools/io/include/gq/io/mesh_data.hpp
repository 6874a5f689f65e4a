// The data the file formats carry: what a Triangle .node or .poly file holds (PlanarInput), what the
// writers write (MeshData), and the lists read back from .ele, .edge and .neigh files.
//
// Every index stored here is 0-based, whatever numbering the file used; the file's own numbering
// (0 or 1, Triangle's convention: the first vertex's number decides) is kept in first_index so that
// output can be numbered the same way. These are plain aggregates: the readers establish the
// invariants written beside each member, the writers check the ones they rely on.
#pragma once

#include <gq/kernel/geometry.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gq::io {

/// An edge between two vertices, by 0-based index, with its boundary marker (0 when the file has no
/// marker column). Used for input segments, output segments and output edges. a == b is possible in
/// input (Triangle accepts such segments); the mesher decides what to do with it.
struct IndexedEdge {
  std::uint32_t a = 0, b = 0;
  int marker = 0;
  friend bool operator==(const IndexedEdge&, const IndexedEdge&) = default;
};

/// A region of a .poly file: a point inside it, its regional attribute and its maximum triangle area
/// (negative: no area constraint for the region).
struct Region {
  Point2 point;
  double attribute = 0.0;
  double max_area = -1.0;
  friend bool operator==(const Region&, const Region&) = default;
};

/// What a .node or a .poly file holds. Invariants after a successful read:
///  - every coordinate, attribute, hole, region point, attribute and area is finite;
///  - point_attributes.size() == points.size() * attributes_per_point (row-major, point by point);
///  - point_markers.size() == (has_point_markers ? points.size() : 0);
///  - every segment's a and b are < points.size();
///  - point_lines.size() == points.size(), segment_lines.size() == segments.size();
///  - first_index is 0 or 1.
struct PlanarInput {
  using Segment = IndexedEdge;
  using Region = io::Region;

  std::vector<Point2> points;
  std::size_t attributes_per_point = 0;
  std::vector<double> point_attributes;
  bool has_point_markers = false;
  std::vector<int> point_markers;

  bool has_segment_markers = false;
  std::vector<Segment> segments;  // empty for a .node file
  std::vector<Point2> holes;
  std::vector<Region> regions;

  /// How the file numbered its vertices (0 or 1); segment endpoints were converted from it.
  int first_index = 0;
  /// Where each point and segment came from, for error messages upstream: the 1-based source line,
  /// in points_source (the .node file when a .poly listed zero vertices) and source.
  std::vector<std::size_t> point_lines;
  std::vector<std::size_t> segment_lines;
  std::string source;
  std::string points_source;
};

/// A mesh as the writers take it. Preconditions of every writer (checked; a violation throws
/// gq::Error before anything is written):
///  - every coordinate and attribute is finite;
///  - point_attributes.size() == points.size() * attributes_per_point, point_markers.size() ==
///    points.size() when has_point_markers (markers are ignored otherwise; edge and segment markers
///    likewise unless has_edge_markers, has_segment_markers);
///  - triangle_attributes.size() == triangles.size() * attributes_per_triangle;
///  - triangles, edges and segments refer to vertices < points.size(); triangles are
///    counterclockwise (not checked: the writers do no geometry);
///  - neighbors is empty or has one entry per triangle, each -1 or < triangles.size(); neighbor i of
///    a triangle is the triangle across the edge opposite its corner i.
struct MeshData {
  using Edge = IndexedEdge;

  std::vector<Point2> points;
  std::size_t attributes_per_point = 0;
  std::vector<double> point_attributes;
  bool has_point_markers = false;
  std::vector<int> point_markers;

  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t attributes_per_triangle = 0;
  std::vector<double> triangle_attributes;
  std::vector<std::array<std::int64_t, 3>> neighbors;

  bool has_edge_markers = false;
  std::vector<Edge> edges;  // for .edge output

  bool has_segment_markers = false;
  std::vector<Edge> segments;  // for .poly output
  std::vector<Point2> holes;
  std::vector<Region> regions;
};

/// The triangles of an .ele file. Invariants after a successful read: every corner index is < the
/// vertex count the reader was given; triangle_attributes.size() == triangles.size() *
/// attributes_per_triangle, all finite; triangle_lines.size() == triangles.size().
struct ElementList {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// 3, or 6 for Triangle's quadratic elements (-o2), whose three midpoint indices are checked and
  /// dropped: triangles holds the corners.
  std::size_t nodes_per_triangle = 3;
  std::size_t attributes_per_triangle = 0;
  std::vector<double> triangle_attributes;
  std::vector<std::size_t> triangle_lines;
};

/// The edges of an .edge file. Invariants after a successful read: every endpoint is < the vertex
/// count the reader was given; every marker is 0 unless has_edge_markers; edge_lines.size() ==
/// edges.size().
struct EdgeList {
  bool has_edge_markers = false;
  std::vector<IndexedEdge> edges;
  std::vector<std::size_t> edge_lines;
};

/// The neighbours of a .neigh file: per triangle, the 0-based triangle across the edge opposite each
/// corner, or -1 for none. Invariants after a successful read: each entry is -1 or < the triangle
/// count the reader was given; neighbor_lines.size() == neighbors.size().
struct NeighborList {
  std::vector<std::array<std::int64_t, 3>> neighbors;
  std::vector<std::size_t> neighbor_lines;
};

/// The planar input as a mesh without triangles, for writing it back (a .node, a .poly).
/// Post: points, attributes, markers, segments, holes and regions copied; no triangles, edges or
/// neighbours.
MeshData to_mesh_data(const PlanarInput& input);

}  // namespace gq::io
