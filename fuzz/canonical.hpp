// What a tree file means, as one string: the window, line count and trim,
// the separator table (each plane as its unordered pair with the normal
// made primitive and pointing from the lower index to the higher), and the
// nodes in pre-order from the root with their splits, labels, emptiness and
// recorded sides -- but not node ids, record order or comments. Two files
// with the same meaning are the same tree; the campaigns' oracle is
// "VERIFIED implies the meaning of the original" (docs/trust-base.md).
#pragma once

#include "checker/checker.hpp"

#include <optional>
#include <string>

namespace psp::fuzz {

// nullopt when the file is not a tree (a node reached twice, an orphan).
// Recorded sides are optional claims (`records 0`); with_records = false
// leaves them out, to compare a file without them.
std::optional<std::string> tree_meaning(const check::TreeFile& t, bool with_records = true);

// Parses the text first; nullopt when it does not parse or is not a tree.
std::optional<std::string> tree_meaning(const std::string& text, bool with_records = true);

// Does the file give recorded sides? (false also when it does not parse)
bool has_records(const std::string& text);

// The trim the file names ("none", "C", ...; empty when it does not parse).
// A mutation may rename the trim and still be a right tree (a CG tree with
// no empty leaf is also the C tree), so the oracle compares with the
// solver's tree of the trim the file names.
std::string trim_named(const std::string& text);

}  // namespace psp::fuzz
