// trustfly security init/check on the real openssl: the generated permissions follow the
// topic table, and every kind of broken directory is caught with a message naming it.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tf/dds/topic_table.hpp"
#include "tf/security/layout.hpp"
#include "tf/security/pki.hpp"
#include "tf/security/policy_xml.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tf::security;

std::vector<TopicAccess> table() {
  std::vector<TopicAccess> topics;
  for (const auto& t : tf::dds::topic_table())
    topics.push_back({std::string(t.id), std::string(t.name), split_roles(t.writer_roles), split_roles(t.reader_roles)});
  return topics;
}

// Topic names under <publish> (true) or <subscribe> (false) of a permissions document.
std::vector<std::string> granted(const std::string& xml, bool publish) {
  const std::string open = publish ? "<publish>" : "<subscribe>", close = publish ? "</publish>" : "</subscribe>";
  std::vector<std::string> names;
  const auto b = xml.find(open);
  if (b == std::string::npos) return names;
  const std::string block = xml.substr(b, xml.find(close, b) - b);
  for (std::size_t at = block.find("<topic>"); at != std::string::npos; at = block.find("<topic>", at + 1)) {
    const auto start = at + 7;
    names.push_back(block.substr(start, block.find("</topic>", start) - start));
  }
  return names;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += s + "\n";
  return out;
}

TEST(SecurityPolicy, EveryRoleOfTheTopicTableIsKnown) {
  const auto roles = tf::dds::security_roles();
  for (const auto& t : table()) {
    for (const auto* list : {&t.writer_roles, &t.reader_roles}) {
      for (const auto& r : *list)
        EXPECT_NE(std::find(roles.begin(), roles.end(), r), roles.end()) << t.name << ": unknown role " << r;
    }
  }
}

TEST(SecurityPolicy, OnlyTheRightRolesWriteTheStreamsThatFlyTheVehicle) {
  const auto topics = table();
  auto writers_of = [&](const std::string& id) {
    for (const auto& t : topics)
      if (t.id == id) return t.writer_roles;
    return std::vector<std::string>{};
  };
  // replay re-publishes recorded runs; it gets an identity only when asked (--replay).
  EXPECT_EQ(writers_of("esn_weights"), (std::vector<std::string>{"learner", "replay"}));
  EXPECT_EQ(writers_of("actuator_command"), (std::vector<std::string>{"controller", "replay"}));
  EXPECT_EQ(writers_of("reference_setpoint"), (std::vector<std::string>{"operator", "replay"}));
  EXPECT_EQ(writers_of("ground_effect_selection"), (std::vector<std::string>{"operator", "replay"}));

  const std::string op = permissions_xml("alice", "operator", 7, topics, 0, 86400);
  EXPECT_EQ(granted(op, true), (std::vector<std::string>{"trustfly/reference/setpoint",
                                                          "trustfly/disturbance/ground_effect_selection"}));
  EXPECT_FALSE(has(granted(op, false), "trustfly/learner/esn_weights"));
  EXPECT_NE(op.find("<subject_name>CN=alice,O=trustfly</subject_name>"), std::string::npos);
  EXPECT_NE(op.find("<default>DENY</default>"), std::string::npos);
  EXPECT_NE(op.find("<domains><id>7</id></domains>"), std::string::npos);

  const std::string tools = permissions_xml("tools", "tools", 7, topics, 0, 86400);
  EXPECT_TRUE(granted(tools, true).empty()) << "tools are read-only";
  EXPECT_EQ(granted(tools, false).size(), topics.size());

  const std::string learner = permissions_xml("learner", "learner", 7, topics, 0, 86400);
  EXPECT_TRUE(has(granted(learner, true), "trustfly/learner/esn_weights"));
  EXPECT_FALSE(has(granted(learner, true), "trustfly/actuator/command"));

  EXPECT_THROW(permissions_xml("x", "pilot", 7, topics, 0, 1), std::invalid_argument);
}

TEST(SecurityPolicy, GovernanceClosesTheDomain) {
  const std::string g = governance_xml(52, table());
  for (const char* s : {"<domains><id>52</id></domains>",
                        "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>",
                        "<enable_join_access_control>true</enable_join_access_control>",
                        "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>",
                        "<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>",
                        "<topic_expression>trustfly/learner/esn_weights</topic_expression>"})
    EXPECT_NE(g.find(s), std::string::npos) << s;
  EXPECT_EQ(g.find("<enable_write_access_control>false"), std::string::npos);
  EXPECT_EQ(governance_domains(g), (std::vector<std::uint32_t>{52}));
}

// The rule of one topic in a governance document.
std::string rule_of(const std::string& governance, const std::string& topic) {
  const auto at = governance.find("<topic_expression>" + topic + "</topic_expression>");
  if (at == std::string::npos) return {};
  return governance.substr(at, governance.find("</topic_rule>", at) - at);
}

TEST(SecurityPolicy, OperatorTopicsHaveSignedSubmessagesSoFastDdsWritersPair) {
  const std::string g = governance_xml(52, table());
  for (const char* t : {"trustfly/reference/setpoint", "trustfly/disturbance/ground_effect_selection"}) {
    const auto rule = rule_of(g, t);
    EXPECT_NE(rule.find("<metadata_protection_kind>SIGN</metadata_protection_kind>"), std::string::npos) << t << rule;
    EXPECT_NE(rule.find("<data_protection_kind>ENCRYPT</data_protection_kind>"), std::string::npos) << t << rule;
  }
  for (const char* t : {"trustfly/state/measured", "trustfly/actuator/command", "trustfly/learner/esn_weights"}) {
    const auto rule = rule_of(g, t);
    ASSERT_FALSE(rule.empty()) << t;
    EXPECT_NE(rule.find("<metadata_protection_kind>NONE</metadata_protection_kind>"), std::string::npos) << t << rule;
  }
}

class SecurityPki : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("tf-pki-test-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  InitOptions options(const std::string& name) const {
    InitOptions o;
    o.dir = root_ / name;
    o.domain_id = 52;
    o.identities = {{"controller", "controller"}, {"learner", "learner"}, {"alice", "operator"}};
    o.topics = table();
    o.days = 2;
    return o;
  }
  static std::string problems(const CheckResult& r) { return joined(r.problems); }

  fs::path root_;
};

TEST_F(SecurityPki, InitMakesADirectoryThatChecksClean) {
  init_pki(options("a"));
  const Layout layout(root_ / "a");
  const auto r = check_pki(layout.dir(), std::time(nullptr));
  EXPECT_TRUE(r.ok()) << problems(r);
  EXPECT_EQ(layout.identity_names(), (std::vector<std::string>{"alice", "controller", "learner"}));
  for (const auto& key : {layout.private_key("controller"), layout.identity_ca_key(), layout.permissions_ca_key()}) {
    struct stat st {};
    ASSERT_EQ(::stat(key.c_str(), &st), 0) << key;
    EXPECT_EQ(st.st_mode & 0777, 0600u) << key;
  }
  EXPECT_NO_THROW(layout.participant_files("learner"));
  EXPECT_THROW(layout.participant_files("mallory"), std::runtime_error);
}

TEST_F(SecurityPki, InitRefusesToOverwriteUnlessForced) {
  init_pki(options("a"));
  try {
    init_pki(options("a"));
    FAIL() << "overwrote an existing PKI";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  auto forced = options("a");
  forced.force = true;
  forced.identities = {{"plant", "plant"}};
  init_pki(forced);
  EXPECT_EQ(Layout(root_ / "a").identity_names(), (std::vector<std::string>{"plant"}));
}

TEST_F(SecurityPki, CheckNamesEveryBrokenPiece) {
  init_pki(options("a"));
  init_pki(options("foreign"));  // another CA pair: a stranger's identical-looking PKI
  const Layout a(root_ / "a"), foreign(root_ / "foreign");

  // Permissions of another identity: the subject does not match the certificate.
  fs::copy_file(a.permissions("learner"), a.permissions("controller"), fs::copy_options::overwrite_existing);
  fs::copy_file(a.permissions_xml("learner"), a.permissions_xml("controller"), fs::copy_options::overwrite_existing);
  // A certificate and key from a foreign identity CA.
  fs::copy_file(foreign.certificate("learner"), a.certificate("learner"), fs::copy_options::overwrite_existing);
  fs::copy_file(foreign.private_key("learner"), a.private_key("learner"), fs::copy_options::overwrite_existing);
  // A key readable by everyone.
  fs::permissions(a.private_key("alice"), fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
  // A governance document signed by a foreign permissions CA.
  fs::copy_file(foreign.governance(), a.governance(), fs::copy_options::overwrite_existing);

  const auto r = check_pki(a.dir(), std::time(nullptr));
  const std::string text = problems(r);
  EXPECT_NE(text.find("controller/permissions.p7s: subject_name 'CN=learner,O=trustfly' does not match"),
            std::string::npos) << text;
  EXPECT_NE(text.find("learner/cert.pem: not issued by the identity CA"), std::string::npos) << text;
  EXPECT_NE(text.find("alice/key.pem: private key is readable by others (mode 0604)"), std::string::npos) << text;
  EXPECT_NE(text.find("governance.p7s: the governance document is not signed by the permissions CA"), std::string::npos)
      << text;
  EXPECT_EQ(r.problems.size(), 4u) << text;

  const auto one = check_identity(a.dir(), "alice", std::time(nullptr));
  EXPECT_EQ(one.problems.size(), 2u) << problems(one);  // its key, and the governance

  // The fast in-process check a service makes at start-up finds the same.
  const auto now = std::time(nullptr);
  EXPECT_NE(problems(preflight_identity(a.dir(), "learner", now)).find("learner/cert.pem: not issued by the identity CA"),
            std::string::npos) << problems(preflight_identity(a.dir(), "learner", now));
  EXPECT_NE(problems(preflight_identity(a.dir(), "controller", now)).find("does not match the certificate's subject"),
            std::string::npos);
  EXPECT_NE(problems(preflight_identity(a.dir(), "alice", now)).find("private key is readable by others"),
            std::string::npos);
  const auto ok = preflight_identity(foreign.dir(), "alice", now);
  EXPECT_TRUE(ok.ok()) << problems(ok);
  EXPECT_EQ(ok.domains, (std::vector<std::uint32_t>{52}));
  EXPECT_NE(problems(preflight_identity(foreign.dir(), "alice", now + 3 * 86400)).find("has expired"), std::string::npos);
}

TEST_F(SecurityPki, CheckSaysWhatHasExpired) {
  init_pki(options("a"));  // valid 2 days
  const auto later = check_pki(root_ / "a", std::time(nullptr) + 3 * 86400);
  const std::string text = problems(later);
  EXPECT_NE(text.find("alice/permissions.p7s: permissions expired at"), std::string::npos) << text;
  EXPECT_NE(text.find("ca/identity_ca.pem: identity CA has expired (valid until"), std::string::npos) << text;
  EXPECT_NE(text.find("controller/cert.pem: certificate of 'controller' has expired"), std::string::npos) << text;
  EXPECT_TRUE(check_pki(root_ / "a", std::time(nullptr)).ok());
  const auto before = check_pki(root_ / "a", std::time(nullptr) - 86400);
  EXPECT_NE(problems(before).find("is not valid yet"), std::string::npos) << problems(before);
}

}  // namespace
