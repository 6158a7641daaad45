#pragma once
// A certificate's derived part compared with the one the checker derives from what it re-proved
// (check/checker.hpp): the recorded JSON must be the derived JSON, member for member, with two
// exceptions.  With enclosure_match::containing, an enclosure {"lo", "hi"} of the derived JSON is
// matched by any recorded enclosure containing it (decided exactly: the same string, or the recorded lo
// rounded up <= the derived lo rounded down, the derived hi rounded up <= the recorded hi rounded down,
// at 8192 bits), so that a recorded enclosure contains the recomputed one (with ::exact, for ranges that
// state where something lies rather than enclose a value, it must be the derived one); and the members
// named `carried` (provenance: software, run, timings, seconds) are taken whole from the recorded JSON,
// at any depth, never used.
// Every recorded member is marked read; a recorded member the derived JSON lacks, or a derived member
// the recorded JSON lacks, is a failed `derived` item naming its path.  Not an API.
#include <initializer_list>
#include <string>

#include "json/json.hpp"

namespace diskcert::check_detail {

using carried_keys = std::initializer_list<const char*>;
inline constexpr carried_keys provenance_keys = {"software", "run", "timings", "seconds"};

// Fails (check_item::derived) at the first difference; `where` prefixes the paths in its message.
enum class enclosure_match { containing, exact };
void require_derived(const json::value& recorded, const json::value& derived, const std::string& where, carried_keys carried = provenance_keys,
                     enclosure_match m = enclosure_match::containing);

}  // namespace diskcert::check_detail
