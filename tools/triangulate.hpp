// The Triangle-compatible meshing command of the gqmesh CLI: `gqmesh [-switches] FILE[.node|.poly]`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gq::tools {

/// Whether args (the command line without the program name) look like a Triangle-style meshing
/// invocation: a switch word starting with '-' whose letters are Triangle's, or a .node/.poly file.
bool is_triangulate_command(const std::vector<std::string_view>& args);

/// Runs it. Returns the exit status (0; 2 for a bad command line, after a message on stderr). Throws
/// gq::Error for bad input (the caller prints it and exits 1).
int run_triangulate(const std::vector<std::string_view>& args);

/// The help text of the meshing switches.
std::string triangulate_help();

}  // namespace gq::tools
