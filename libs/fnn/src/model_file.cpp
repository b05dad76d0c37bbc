#include "tf/fnn/model_file.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "tf/params/checks.hpp"

namespace tf::fnn {

static_assert(std::endian::native == std::endian::little, "the model codec assumes a little-endian host");

void FnnModel::validate() const {
  topology.validate();
  const auto check_names = [](const std::vector<std::string>& names, int expected, const char* field) {
    if (static_cast<int>(names.size()) != expected) {
      params::fail_range(field, std::to_string(expected) + " names", names.size());
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty() || names[i].size() > 255) {
        params::fail_range(std::string(field) + "[" + std::to_string(i) + "] length", "1..255 bytes",
                           names[i].size());
      }
    }
  };
  check_names(input_names, topology.input_count, "input_names");
  check_names(output_names, topology.output_count, "output_names");
  if (input_scaler.channel_count() != topology.input_count)
    params::fail_range("input_scaler channels", std::to_string(topology.input_count), input_scaler.channel_count());
  if (output_scaler.channel_count() != topology.output_count)
    params::fail_range("output_scaler channels", std::to_string(topology.output_count),
                       output_scaler.channel_count());
  if (parameters.size() != topology.parameter_count())
    params::fail_range("parameters", std::to_string(topology.parameter_count()) + " values for the topology",
                       parameters.size());
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!std::isfinite(parameters[i])) params::fail_range("parameters[" + std::to_string(i) + "]", "finite", parameters[i]);
  }
}

namespace {

std::uint64_t fnv1a(const std::byte* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<std::uint64_t>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Out {
 public:
  template <class T>
  void put(T value) {
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    bytes.insert(bytes.end(), p, p + s.size());
  }
  std::vector<std::byte> bytes;
};

class In {
 public:
  In(const std::vector<std::byte>& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what, std::size_t at) const {
    std::ostringstream s;
    s << source_ << ": offset " << at << ": " << field << ": " << what;
    throw ModelFileError(s.str());
  }
  template <class T>
  T get(const std::string& field) {
    if (bytes_.size() - pos_ < sizeof(T)) {
      fail(field, "file ends (" + std::to_string(bytes_.size()) + " bytes) before this field", pos_);
    }
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::uint32_t get_count(const std::string& field, std::uint32_t lo, std::uint32_t hi) {
    const std::size_t at = pos_;
    const auto v = get<std::uint32_t>(field);
    if (v < lo || v > hi) {
      fail(field, "expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v), at);
    }
    return v;
  }
  double get_finite(const std::string& field) {
    const std::size_t at = pos_;
    const auto v = get<double>(field);
    if (!std::isfinite(v)) fail(field, "expected a finite value, got " + std::to_string(v), at);
    return v;
  }
  std::string get_string(const std::string& field, std::uint32_t max_length) {
    const std::uint32_t n = get_count(field + " length", 0, max_length);
    if (bytes_.size() - pos_ < n) fail(field, "file ends inside the text", pos_);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }
  std::size_t size() const { return bytes_.size(); }
  const std::byte* data() const { return bytes_.data(); }

 private:
  const std::vector<std::byte>& bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<std::byte> encode_model(const FnnModel& model) {
  model.validate();
  Out o;
  for (const char c : kModelMagic) o.put(c);
  o.put(kModelFormatVersion);
  o.put(static_cast<std::uint32_t>(model.topology.input_count));
  o.put(static_cast<std::uint32_t>(model.topology.hidden_layer_count));
  o.put(static_cast<std::uint32_t>(model.topology.units_per_layer));
  o.put(static_cast<std::uint32_t>(model.topology.output_count));
  o.put(kActivationTanhLinear);
  for (const auto& n : model.input_names) o.put_string(n);
  for (const auto& n : model.output_names) o.put_string(n);
  for (const double v : model.input_scaler.min()) o.put(v);
  for (const double v : model.input_scaler.max()) o.put(v);
  for (const double v : model.output_scaler.min()) o.put(v);
  for (const double v : model.output_scaler.max()) o.put(v);
  o.put(static_cast<std::uint64_t>(model.parameters.size()));
  for (const double v : model.parameters) o.put(v);
  o.put_string(model.provenance);
  o.put(fnv1a(o.bytes.data(), o.bytes.size()));
  return o.bytes;
}

FnnModel decode_model(const std::vector<std::byte>& bytes, const std::string& source) {
  In in(bytes, source);
  char magic[8];
  for (char& c : magic) c = in.get<char>("magic");
  if (std::memcmp(magic, kModelMagic, 8) != 0) {
    in.fail("magic", "not a trustfly FNN model (expected \"TFFNNMDL\")", 0);
  }
  const std::size_t version_at = in.pos();
  const auto version = in.get<std::uint32_t>("format version");
  if (version != kModelFormatVersion) {
    in.fail("format version", "expected " + std::to_string(kModelFormatVersion) + ", got " + std::to_string(version),
            version_at);
  }
  FnnModel m;
  m.topology.input_count = static_cast<int>(in.get_count("input_count", 1, 4096));
  m.topology.hidden_layer_count = static_cast<int>(in.get_count("hidden_layer_count", 1, 64));
  m.topology.units_per_layer = static_cast<int>(in.get_count("units_per_layer", 1, 4096));
  m.topology.output_count = static_cast<int>(in.get_count("output_count", 1, 4096));
  in.get_count("activation", kActivationTanhLinear, kActivationTanhLinear);
  for (int i = 0; i < m.topology.input_count; ++i)
    m.input_names.push_back(in.get_string("input_names[" + std::to_string(i) + "]", 255));
  for (int i = 0; i < m.topology.output_count; ++i)
    m.output_names.push_back(in.get_string("output_names[" + std::to_string(i) + "]", 255));
  const auto ranges = [&](int n, const std::string& field) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = in.get_finite(field + "[" + std::to_string(i) + "]");
    return v;
  };
  const Eigen::VectorXd in_min = ranges(m.topology.input_count, "input_min");
  const Eigen::VectorXd in_max = ranges(m.topology.input_count, "input_max");
  const Eigen::VectorXd out_min = ranges(m.topology.output_count, "output_min");
  const Eigen::VectorXd out_max = ranges(m.topology.output_count, "output_max");
  try {
    m.input_scaler = MinMaxScaler(in_min, in_max);
    m.output_scaler = MinMaxScaler(out_min, out_max);
  } catch (const std::invalid_argument& e) {
    in.fail("normalisation", e.what(), in.pos());
  }
  const std::size_t count_at = in.pos();
  const auto count = in.get<std::uint64_t>("parameter_count");
  if (count != m.topology.parameter_count()) {
    in.fail("parameter_count",
            "expected " + std::to_string(m.topology.parameter_count()) + " for the topology, got " +
                std::to_string(count),
            count_at);
  }
  m.parameters.resize(count);
  for (std::size_t i = 0; i < count; ++i) m.parameters[i] = in.get_finite("parameters[" + std::to_string(i) + "]");
  m.provenance = in.get_string("provenance", 1u << 20);
  const std::size_t checksum_at = in.pos();
  const std::uint64_t expected = fnv1a(in.data(), checksum_at);
  const auto stored = in.get<std::uint64_t>("checksum");
  if (stored != expected) in.fail("checksum", "does not match the contents (file damaged)", checksum_at);
  if (in.pos() != in.size()) {
    in.fail("end of file", std::to_string(in.size() - in.pos()) + " unexpected trailing bytes", in.pos());
  }
  return m;
}

void write_model_file(const std::filesystem::path& path, const FnnModel& model) {
  const auto bytes = encode_model(model);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw ModelFileError(path.string() + ": cannot write the model file");
}

FnnModel read_model_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path.string() + ": cannot open the model file");
  std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(raw.size());
  std::memcpy(bytes.data(), raw.data(), raw.size());
  return decode_model(bytes, path.string());
}

void require_signature(const FnnModel& model, const std::vector<std::string>& input_names,
                       const std::vector<std::string>& output_names, const std::string& source) {
  const auto check = [&](const std::vector<std::string>& got, const std::vector<std::string>& want,
                         const char* field) {
    if (got.size() != want.size()) {
      throw ModelFileError(source + ": " + field + ": expected " + std::to_string(want.size()) + " entries, got " +
                           std::to_string(got.size()));
    }
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (got[i] != want[i]) {
        throw ModelFileError(source + ": " + field + "[" + std::to_string(i) + "]: expected '" + want[i] +
                             "', got '" + got[i] + "'");
      }
    }
  };
  check(model.input_names, input_names, "input_names");
  check(model.output_names, output_names, "output_names");
}

}  // namespace tf::fnn
