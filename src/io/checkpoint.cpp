#include "io/checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>

#include "core/error.hpp"
#include "core/sphere.hpp"
#include "io/atomic_file.hpp"

namespace dustsim {

namespace {

constexpr char kMagic[8] = {'D', 'U', 'S', 'T', 'C', 'K', 'P', '1'};

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <class T>
void put_array(std::string& out, const std::vector<T>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// Reads from a byte buffer, failing with the file's name on any shortfall.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  template <class T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  void get_array(std::vector<T>& v, std::size_t n) {
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string get_bytes(std::size_t n) {
    if (n > bytes_.size() - at_) fail("truncated (the file ends early)");
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::size_t position() const { return at_; }
  [[noreturn]] void fail(const std::string& what) const { throw InputError("checkpoint " + path_, "", what); }

 private:
  void take(void* dst, std::size_t n) {
    if (n > bytes_.size() - at_) fail("truncated (the file ends early)");
    std::memcpy(dst, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  const std::string& path_;
  std::size_t at_ = 0;
};

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const Particles& p = c.particles;
  if (c.reference_positions.size() != p.size()) throw std::logic_error("checkpoint: reference positions size");
  std::string out;
  out.append(kMagic, sizeof kMagic);
  const std::string meta = c.metadata.dump();
  put<std::uint64_t>(out, meta.size());
  out += meta;
  put<std::uint64_t>(out, p.size());
  for (const auto* v : {&p.position, &p.velocity, &p.spin, &p.force, &p.torque, &c.reference_positions}) put_array(out, *v);
  put_array(out, p.radius);
  put_array(out, p.id);
  put_array(out, p.origin);
  put<std::uint64_t>(out, fnv1a(out));
  write_file_atomically(path, [&](std::ostream& s) { s.write(out.data(), static_cast<std::streamsize>(out.size())); });
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint", path, "cannot be opened");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_checkpoint(bytes, path);
}

Checkpoint parse_checkpoint(const std::string& bytes, const std::string& path) {
  Reader r(bytes, path);
  if (bytes.size() < sizeof kMagic + 16 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    r.fail("not a dustsim checkpoint (wrong magic)");
  r.get_bytes(sizeof kMagic);
  const auto meta_len = r.get<std::uint64_t>();
  if (meta_len > bytes.size()) r.fail("truncated (metadata longer than the file)");
  Checkpoint c;
  c.metadata = nlohmann::json::parse(r.get_bytes(meta_len), nullptr, false);
  if (c.metadata.is_discarded() || !c.metadata.is_object()) r.fail("metadata is not valid JSON");
  for (const char* key : {"step", "density", "box"})
    if (!c.metadata.contains(key) || !c.metadata[key].is_number()) r.fail(std::string("metadata lacks \"") + key + "\"");
  const auto n = r.get<std::uint64_t>();
  // 6 vectors + radius + id + origin per grain, then the checksum.
  const std::uint64_t per_grain = 6 * sizeof(Vec3) + sizeof(double) + sizeof(std::uint32_t) + sizeof(std::uint8_t);
  if (n > bytes.size() / per_grain || r.position() + n * per_grain + 8 != bytes.size())
    r.fail("truncated or padded: the size does not match " + std::to_string(n) + " grains");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != fnv1a(bytes.substr(0, bytes.size() - 8))) r.fail("checksum mismatch (the file is corrupt)");

  Particles& p = c.particles;
  for (auto* v : {&p.position, &p.velocity, &p.spin, &p.force, &p.torque, &c.reference_positions}) r.get_array(*v, n);
  r.get_array(p.radius, n);
  r.get_array(p.id, n);
  r.get_array(p.origin, n);
  const double density = c.metadata["density"].get<double>();
  if (!(density > 0) || !std::isfinite(density)) r.fail("density must be positive");
  p.mass.resize(n);
  p.inv_mass.resize(n);
  p.inv_inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double rad = p.radius[i];
    if (!(rad > 0) || !std::isfinite(rad)) r.fail("grain " + std::to_string(i) + " has a bad radius");
    for (const Vec3& v : {p.position[i], p.velocity[i], p.spin[i], p.force[i], p.torque[i]})
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        r.fail("grain " + std::to_string(i) + " has non-finite values");
    // The same expressions as Particles::add, so masses are bit-identical.
    p.mass[i] = 4.0 / 3.0 * std::numbers::pi * rad * rad * rad * density;
    p.inv_mass[i] = 1.0 / p.mass[i];
    p.inv_inertia[i] = 1.0 / sphere_moment_of_inertia(p.mass[i], rad);
  }
  return c;
}

}  // namespace dustsim
