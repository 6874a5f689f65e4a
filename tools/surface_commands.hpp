// The curved-surface commands of the CLI: `gqmesh surface SPEC ...` (the surface mesher),
// `gqmesh circumcenter SPEC ax ay az bx by bz cx cy cz` and
// `gqmesh incircle SPEC ax ay az bx by bz cx cy cz dx dy dz`.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gq/kernel/surface.hpp>

namespace gq::tools {

/// The surface a SPEC names: sphere(r), ellipsoid(a,b,c), torus(R,r),
/// implicit("EXPR",xmin,ymin,zmin,xmax,ymax,zmax). Throws gq::Error naming what is wrong.
std::shared_ptr<const ImplicitSurface> parse_surface_spec(const std::string& spec);

/// A SPEC for the surface mesher: the surface, a box that holds it, and the cell of the
/// marching-tetrahedra start (a third of the thinnest radius; for implicit, a twelfth of the
/// box's thinnest side).
struct SurfaceSpec {
  std::shared_ptr<const ImplicitSurface> surface;
  Box3 box;
  double cell = 0;
};
SurfaceSpec parse_surface_mesh_spec(const std::string& spec);

/// `gqmesh surface SPEC [--size H] [--angle DEG] [--distance EPS] [--cell C] [--budget N] [-o FILE]
/// [-V]`: Chew's Algorithm B on a closed surface. Returns the exit status (2: bad usage).
int run_surface(const std::vector<std::string_view>& args);

/// `gqmesh circumcenter SPEC ax ay az bx by bz cx cy cz` (args after the command word): prints
/// `x y z bound status` with 17 significant digits. Returns the exit status (2: bad usage).
int run_circumcenter(const std::vector<std::string_view>& args);

/// `gqmesh incircle SPEC ax ay az bx by bz cx cy cz dx dy dz`: prints `SIGN WORD HOW BITS` (see
/// surface_help()). Returns the exit status (2: bad usage).
int run_incircle(const std::vector<std::string_view>& args);

/// The help lines of the surface commands.
std::string surface_help();

}  // namespace gq::tools
