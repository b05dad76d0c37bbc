#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace tf::service {

template <class T, class Convert>
auto wait_for_step(dds::Reader<T>& reader, std::uint64_t step, std::chrono::nanoseconds timeout, Convert&& convert)
    -> std::decay_t<decltype(convert(std::declval<const T&>()))> {
  return wait_for_step_if(reader, step, timeout, [](const T&) { return true; }, std::forward<Convert>(convert));
}

template <class T, class Accept, class Convert>
auto wait_for_step_if(dds::Reader<T>& reader, std::uint64_t step, std::chrono::nanoseconds timeout, Accept&& accept,
                      Convert&& convert) -> std::decay_t<decltype(convert(std::declval<const T&>()))> {
  using Result = std::decay_t<decltype(convert(std::declval<const T&>()))>;
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (true) {
    std::optional<Result> found;
    reader.take_each([&](const T& s, const dds_sample_info_t&) {
      if (s.step == step && !found && accept(s)) found = convert(s);
    });
    if (found) return std::move(*found);
    if (stop_requested()) {
      throw std::runtime_error("stopped while waiting on topic '" + std::string(reader.spec().name) + "'");
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= give_up) {
      throw std::runtime_error("no sample for step " + std::to_string(step) + " on topic '" +
                               std::string(reader.spec().name) + "' within " +
                               std::to_string(std::chrono::duration<double>(timeout).count()) +
                               " s (is its publisher running?)");
    }
    reader.wait(std::min<std::chrono::nanoseconds>(give_up - now, std::chrono::milliseconds(100)));
  }
}

}  // namespace tf::service
