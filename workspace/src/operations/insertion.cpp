// What the insertion operations (FIT, DOUBLE-INSERT) share: the pair
// constraints of section 4.3 and the close-fit rule of section 4.6.

#include <algorithm>

#include "builtin.hpp"
#include "tenon/core/text.hpp"

namespace tenon::operations {

std::string Number(double value) { return FormatNumber(value); }

bool AdmitsInsertion(int k, std::span<const PairView> pairs, std::string* why) {
  auto fail = [&](auto reason) {
    if (why) *why = reason();
    return false;
  };
  for (const PairView& p : pairs) {
    switch (k) {
      case 0:  // the receiving feature is hollow
        if (!IsHollow(p.second->type))
          return fail([&] { return p.second.Name() + " (" + std::string(ToString(p.second->type)) + ") is not hollow"; });
        break;
      case 1:  // threads mate only by THREAD
        if (p.first->type == FeatureType::kThread)
          return fail([&] { return p.first.Name() + " is a thread: threads mate only by THREAD"; });
        break;
      default: {  // "at least as large": equal sizes fit; a relative 1e-9 absorbs rounding
        const double a = p.first->ProfileSize(), b = p.second->ProfileSize();
        if (a > b * (1 + 1e-9))
          return fail([&] {
            return p.first.Name() + " (size " + Number(a) + ") is larger than " + p.second.Name() + " (size " +
                   Number(b) + ")";
          });
      }
    }
  }
  return true;
}

bool CloseFit(const Feature& inserted, const Feature& receiver, const Tolerances& tolerances) {
  const double a = inserted.ProfileSize(), b = receiver.ProfileSize();
  return b - a <= tolerances.close_fit * b;
}

double ReceivingDepth(const Feature& receiver) { return IsHollow(receiver.type) ? receiver.depth : 0.0; }

}  // namespace tenon::operations
