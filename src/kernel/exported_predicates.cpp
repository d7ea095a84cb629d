// The out-of-line predicates of tessera/predicates.hpp, for code outside the library: each is
// the library's inline filter (kernel/filters.hpp), compiled here with the library's flags.
// This file alone sees both the declarations and the inline definitions.
#undef TESSERA_INLINE_PREDICATES
#include "tessera/predicates.hpp"

#include "kernel/filters.hpp"

namespace tessera {

int orient2d(const double* a, const double* b, const double* c) noexcept { return filters::orient2d(a, b, c); }

int orient3d(const double* a, const double* b, const double* c, const double* d) noexcept {
  return filters::orient3d(a, b, c, d);
}

int orient2d_projected(const double* a, const double* b, const double* c, int axis) noexcept {
  return filters::orient2d_projected(a, b, c, axis);
}

int incircle(const double* a, const double* b, const double* c, const double* d) noexcept {
  return filters::incircle(a, b, c, d);
}

double insphere_determinant(const double* a, const double* b, const double* c, const double* d,
                            const double* e) noexcept {
  return filters::insphere_determinant(a, b, c, d, e);
}

int insphere(const double* a, const double* b, const double* c, const double* d, const double* e) noexcept {
  return filters::insphere(a, b, c, d, e);
}

int incircle_sos(const double* a, const double* b, const double* c, const double* d, std::uint32_t ia,
                 std::uint32_t ib, std::uint32_t ic, std::uint32_t id) noexcept {
  return filters::incircle_sos(a, b, c, d, ia, ib, ic, id);
}

int insphere_sos(const double* a, const double* b, const double* c, const double* d, const double* e,
                 std::uint32_t ia, std::uint32_t ib, std::uint32_t ic, std::uint32_t id, std::uint32_t ie) noexcept {
  return filters::insphere_sos(a, b, c, d, e, ia, ib, ic, id, ie);
}

int incircle_sos(const double* a, const double* b, const double* c, const double* d) noexcept {
  return filters::incircle_sos(a, b, c, d);
}

int insphere_sos(const double* a, const double* b, const double* c, const double* d, const double* e) noexcept {
  return filters::insphere_sos(a, b, c, d, e);
}

}  // namespace tessera
