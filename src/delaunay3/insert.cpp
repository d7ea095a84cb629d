// The 3D insertion (insert.hpp) for the Delaunay triangulation (Delaunay3).
#include "insert.hpp"

namespace tessera {

TESSERA_BUILDER3(InSphere3)

}  // namespace tessera
