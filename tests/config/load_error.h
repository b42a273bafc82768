#pragma once
// What a config loader says of a document: the InputError it throws for `text` written to
// a fresh folder as `name`, without the folder, or "no error".
#include <string>

#include "pilepick/core/error.h"
#include "temp_dir.h"

namespace pilepick::testing {

template <typename Load>
std::string loadError(const std::string& name, const std::string& text, Load load) {
  TempDir dir;
  try {
    load(dir.write(name, text));
  } catch (const InputError& e) {
    return std::string(e.what()).substr(dir.path().string().size() + 1);
  }
  return "no error";
}

}  // namespace pilepick::testing
