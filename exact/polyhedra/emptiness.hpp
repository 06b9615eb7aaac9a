// The answer of the emptiness test (SPEC §6): does a cone's open interior
// contain a real line (a point of the Grassmann quadric)?
#pragma once

#include <cstdint>

namespace psp {

// Emptiness of a leaf's open cone with respect to the Grassmann quadric.
enum class Emptiness : std::int8_t { Unknown = 0, Empty = 1, NonEmpty = 2 };

}  // namespace psp
