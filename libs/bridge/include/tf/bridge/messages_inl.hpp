#pragma once
#include <cstring>
#include <stdexcept>
#include <string>

namespace tf::bridge {

template <std::size_t N>
void copy_bounded(std::string_view text, char (&out)[N], std::string_view field) {
  if (text.size() >= N) {
    throw std::invalid_argument(std::string(field) + ": '" + std::string(text) + "' is longer than " +
                                std::to_string(N - 1) + " characters");
  }
  std::memcpy(out, text.data(), text.size());
  out[text.size()] = '\0';
}

}  // namespace tf::bridge
