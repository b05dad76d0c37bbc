// Writes wire_decode_fuzz's seed corpus: for every topic of the table, a selector byte and
// the CDR of a sample of its type (encoded by our codec, as a service sends it); for the
// weight snapshot also one of the readout's exact size, a longer one and a cut one.
// Usage: wire_seed_corpus DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "tf/bridge/snapshot.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/dds/types.hpp"

namespace {

void write_seed(const std::filesystem::path& path, std::size_t selector, const std::vector<std::byte>& cdr) {
  std::ofstream out(path, std::ios::binary);
  const char s = static_cast<char>(selector);
  out.write(&s, 1);
  out.write(reinterpret_cast<const char*>(cdr.data()), static_cast<std::streamsize>(cdr.size()));
}

std::vector<std::byte> snapshot_cdr(std::size_t weights) {
  std::vector<double> w(weights, 0.125);
  tf::esn::SnapshotView view;
  view.version = 3;
  view.trained_through_step = 40;
  view.reservoir_fingerprint = 0x1234;
  view.feature_count = 101;
  view.output_count = 6;
  view.weights_rowmajor = w;
  return tf::dds::encode(tf::bridge::to_message({1, 41, 0.82, 0}, view, {}));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: wire_seed_corpus DIR\n");
    return 2;
  }
  const std::filesystem::path dir(argv[1]);
  const auto table = tf::dds::topic_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const dds_topic_descriptor_t* d = tf::dds::descriptor_for_type(table[i].type_name);
    std::vector<unsigned char> zero(d->m_size, 0);
    write_seed(dir / ("topic-" + std::to_string(i)), i, tf::dds::encode_cdr(*d, zero.data()));
    if (table[i].type_name == "trustfly::EsnWeightSnapshot") {
      write_seed(dir / "snapshot-exact", i, snapshot_cdr(606));
      write_seed(dir / "snapshot-longer", i, snapshot_cdr(1212));
      auto cut = snapshot_cdr(606);
      cut.resize(cut.size() / 2);
      write_seed(dir / "snapshot-cut", i, cut);
    }
  }
  return 0;
}
