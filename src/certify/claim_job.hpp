#pragma once
// The certify run a (non-derivation) claim needs: its region, range (none: endpoints only), width,
// published values, witnesses, and the sixth-order test for an end_stability claim.
#include <vector>

#include "certify/certify.hpp"
#include "proof/claim.hpp"

namespace diskcert {

inline certify_options certify_job(const claim& c, const std::vector<published_endpoint>& published) {
  certify_options co;
  co.region = c.region;
  co.width = c.width;
  co.published = published;
  co.witnesses = c.witnesses;
  co.higher_order = c.kind == claim_kind::end_stability;
  if (c.range_lo.empty()) co.whole_curve = false;
  else { co.range_lo = c.range_lo; co.range_hi = c.range_hi; }
  return co;
}

}  // namespace diskcert
