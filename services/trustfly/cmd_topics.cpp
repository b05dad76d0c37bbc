// `trustfly topics`: the topic table (names, types, QoS), or the IDL contract itself.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/idl/idl_text.hpp"

namespace tf::cli {

void register_topics(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("topics", "print every trustfly topic with its type and QoS");
  auto show_idl = std::make_shared<bool>(false);
  cmd->add_flag("--idl", *show_idl, "print the IDL contract (idl/trustfly.idl) instead");
  cmd->callback([&action, show_idl] {
    action = [show_idl] {
      if (*show_idl) {
        const auto text = tf::idl::trustfly_idl_text();
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
      }
      std::fputs(tf::dds::format_topic_table().c_str(), stdout);
      std::puts("\nDeadlines are the 500 Hz real-time defaults; lockstep runs drop them. "
                "'-' means none/infinite.");
      return 0;
    };
  });
}

}  // namespace tf::cli
