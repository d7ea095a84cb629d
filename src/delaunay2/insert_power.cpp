// The 2D insertion (insert.hpp) for weighted points (the regular triangulation).
#include "insert.hpp"

namespace tessera {

TESSERA_BUILDER2(PowerTest2)

}  // namespace tessera
