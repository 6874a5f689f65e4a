#include <gq/mesher/version.hpp>

namespace gq {

const char* version() noexcept { return GQ_VERSION_STRING; }

}  // namespace gq
