#pragma once
#include <string_view>

namespace tf::idl {
/// The complete text of idl/trustfly.idl as built into this binary.
std::string_view trustfly_idl_text();
}  // namespace tf::idl
