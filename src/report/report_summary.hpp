#pragma once
// The summary a report opens with (index.md / index.html), read from the claim reports in a folder:
// the certified ends beside the printed ones, what the comparison finds, and what is certified,
// refuted, undecided and not proved.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "proof/claim_limits.hpp"

namespace diskcert {

struct summary_end {
  long region = 0;
  std::string side, printed, certified, rounded;  // certified: the bracket, common digits once
  std::optional<bool> published_correctly_rounded, inside_section;  // the printed value correctly rounded?  inside the section?  (unset: undecided)
};

struct report_summary {
  std::vector<summary_end> ends;                       // by region, left before right
  std::vector<long> inner_regions;                     // regions whose printed section lies inside the certified one
  std::vector<std::string> certified, refuted, undecided;  // claim statements
  std::vector<std::string> not_proved;                 // the does_not_prove items of the claims, once each, but a
                                                       // region's rest_of_curve when a whole-range claim of it is present
  // as read: every item with its claim's region and kind, and the regions with a whole-range claim
  struct limit_item {
    long region;
    std::optional<limit_kind> kind;  // unset: a kind this reader does not know
    std::string text, claim;
  };
  // not_proved grouped by claim: each group the claims (in folder order) that share exactly these items,
  // each item once, in the order first read
  struct limit_group {
    std::vector<std::string> claims, texts;
  };
  std::vector<limit_group> not_proved_by_claim;
  std::vector<limit_item> limits;
  std::set<long> whole_range_regions;
};

// Reads the claim reports dir/<claim>.json of the claims named (claims.tsv's first column); a
// missing file or one that is not a claim report is skipped.
report_summary read_summary(const std::string& dir, const std::vector<std::string>& claims);
std::string summary_markdown(const report_summary& s);

}  // namespace diskcert
