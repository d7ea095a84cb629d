// The 3D insertion (insert.hpp) for weighted points (the regular triangulation).
#include "insert.hpp"

namespace tessera {

TESSERA_BUILDER3(PowerTest3)

}  // namespace tessera
