#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// Every field from its list, so a new field is resized with the others.
#define FEMXDEM_RESIZE_(type, name, fill) name.resize(n, type{fill});

void DiscArrays::resize(std::size_t n) {
  FEMXDEM_DISC_FIELDS(FEMXDEM_RESIZE_)
}

void ContactArrays::resize(std::size_t n) {
  FEMXDEM_CONTACT_FIELDS(FEMXDEM_RESIZE_)
}

#undef FEMXDEM_RESIZE_

void BondArrays::push(std::int32_t a, std::int32_t b, double p, bool is_strong) {
  // Every field gets its list value first, so a new field stays as long as the others.
#define FEMXDEM_PUSH_(type, name, fill) name.push_back(type{fill});
  FEMXDEM_BOND_FIELDS(FEMXDEM_PUSH_)
#undef FEMXDEM_PUSH_
  i.back() = a;
  j.back() = b;
  pstar.back() = p;
  strong.back() = is_strong ? 1 : 0;
}

}  // namespace femxdem::dem
