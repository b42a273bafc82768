#pragma once
/// \file
/// \brief The hand's two tools.

namespace pilepick {

/// \brief What holds the object: the parallel jaws, or the suction cup in front of the
/// closed jaws, for what the jaws cannot span (a flat face of a wide object).
enum class Tool { Jaws, Suction };

/// \brief "jaws" or "suction".
inline const char* toString(Tool t) { return t == Tool::Suction ? "suction" : "jaws"; }

}  // namespace pilepick
