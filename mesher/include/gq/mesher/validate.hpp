// validate(): the exact self-check of a triangulation, for tests, fuzzers and users' own property
// tests. Every geometric check uses the exact predicates on the stored doubles.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <gq/mesher/triangulation.hpp>

namespace gq {

/// What validate() checks; all on by default.
struct ValidateOptions {
  bool delaunay = true;   ///< every unconstrained edge is locally Delaunay (exact in-circle)
  bool segments = true;   ///< every inserted segment is a chain of constrained edges carrying its id
  std::size_t max_problems = 20;  ///< stop listing after this many
};

/// The findings of validate(): empty problems means valid.
struct ValidationReport {
  std::vector<std::string> problems;
  std::size_t vertices = 0, triangles = 0, edges = 0, constrained_edges = 0;
  bool ok() const noexcept { return problems.empty(); }
  /// The problems, one per line (or "valid").
  std::string summary() const;
};

/// Checks, exactly: mutual neighbour links with matching vertices; every real triangle strictly
/// counterclockwise; no vertex pair joined by two edges; every live vertex in a triangle and its
/// corner pointer right; ghost triangles closing a convex hull; the Euler characteristic of the
/// sphere (V - E + F = 2 with the vertex at infinity); constrained edges labelled on both sides;
/// every segment a chain of edges carrying its id from its first endpoint to its second, and no
/// edge carrying an id off that chain; every input vertex of build() present; and (options.delaunay)
/// every unconstrained interior edge locally Delaunay.
ValidationReport validate(const Triangulation& t, const ValidateOptions& options = {});

}  // namespace gq
