#include "dem/checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/atomic_file.hpp"

namespace anomdiff::dem {

namespace {

constexpr char kMagic[8] = {'A', 'N', 'D', 'M', 'C', 'K', 'P', 'T'};
// 2: exit ids, exits.csv, sample displacements, pile rows; 3: reinsertion on the free surface
// (grains in flight, landing speed), surface.csv and its extremes; 4: the follow-time tracks;
// 5: the checksum of each output stream (a resume verifies what it continues).
constexpr std::uint32_t kVersion = 5;

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    out.append(p, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out.append(s);
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : data_(s) {}
  template <class T>
  bool get(T& v) {
    if (pos_ + sizeof(T) > data_.size()) return false;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  template <class T>
  bool get_vector(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!get(n) || n > (data_.size() - pos_) / sizeof(T)) return false;
    v.resize(n);
    if (n) std::memcpy(v.data(), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return true;
  }
  bool get_string(std::string& s) {
    std::uint64_t n = 0;
    if (!get(n) || n > data_.size() - pos_) return false;
    s.assign(data_, pos_, n);
    pos_ += n;
    return true;
  }
  [[nodiscard]] bool at_end() const noexcept { return pos_ == data_.size(); }

 private:
  const std::string& data_;
  std::size_t pos_ = 0;
};

// The particle arrays in one fixed order, for writing (F = put_vector) and reading.
template <class P, class F>
bool for_each_array(P& p, F&& f) {
  return f(p.x) && f(p.y) && f(p.vx) && f(p.vy) && f(p.omega) && f(p.fx) && f(p.fy) &&
         f(p.torque) && f(p.radius) && f(p.inv_mass) && f(p.inv_inertia) && f(p.id);
}

// A checkpoint whose checksum holds but whose parts do not fit together (a forged or
// miscomputed file) must be refused, not restored: restore() indexes the arrays by each other.
bool consistent(const Checkpoint& c) {
  const auto& s = c.simulation;
  const auto& o = c.outputs;
  const std::size_t n = s.particles.x.size();
  bool same = true;
  for_each_array(s.particles, [&](const auto& v) {
    same = same && v.size() == n;
    return true;
  });
  const std::size_t w = s.walls.x.size();
  if (!same || s.walls.y.size() != w || s.walls.radius.size() != w || s.walls.group.size() != w) {
    return false;
  }
  if (s.phase != static_cast<int>(Phase::kPreparation) &&
      s.phase != static_cast<int>(Phase::kDischarge)) {
    return false;
  }
  if (s.in_flight.size() != s.in_flight_since.size() || s.exit_times.size() != s.exit_ids.size()) {
    return false;
  }
  for (std::int32_t i : s.in_flight) {
    if (i < 0 || static_cast<std::size_t>(i) >= n) return false;
  }
  for (WallGroup g : s.walls.group) {
    if (static_cast<std::uint8_t>(g) > static_cast<std::uint8_t>(WallGroup::kHopper)) return false;
  }
  if (o.field_nx < 0 || o.field_ny < 0 ||
      o.field_sum_vy.size() != static_cast<std::size_t>(o.field_nx) * o.field_ny ||
      o.field_count.size() != o.field_sum_vy.size()) {
    return false;
  }
  if (o.prev_y.size() != o.prev_x.size() || o.prev_id.size() != o.prev_x.size() ||
      o.follow_seen.size() != o.follow_id.size() || o.file_hashes.size() != o.file_sizes.size()) {
    return false;
  }
  return o.exits_written >= 0 && static_cast<std::size_t>(o.exits_written) <= s.exit_times.size();
}

}  // namespace

std::string serialize(const Checkpoint& c) {
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
  w.put(kVersion);
  w.put_string(c.config_json);
  const auto& s = c.simulation;
  w.put(s.steps);
  w.put(s.open_step);
  w.put(s.phase);
  w.put(static_cast<std::uint8_t>(s.settled));
  w.put(s.ke_at_opening);
  w.put(s.max_landing_speed);
  w.put_vector(s.in_flight);
  w.put_vector(s.in_flight_since);
  w.put(s.max_flight_steps);
  w.put(s.next_id);
  w.put(s.rng);
  for_each_array(s.particles, [&](const auto& v) {
    w.put_vector(v);
    return true;
  });
  w.put_vector(s.walls.x);
  w.put_vector(s.walls.y);
  w.put_vector(s.walls.radius);
  w.put_vector(s.walls.group);
  w.put_vector(s.exit_times);
  w.put_vector(s.exit_ids);
  const auto& o = c.outputs;
  w.put(o.window_x0);
  w.put(o.window_y0);
  w.put(o.field_nx);
  w.put(o.field_ny);
  w.put(o.field_y_top);
  w.put_vector(o.field_sum_vy);
  w.put_vector(o.field_count);
  w.put_vector(o.file_sizes);
  w.put_vector(o.file_hashes);
  w.put(o.exits_written);
  w.put_vector(o.prev_x);
  w.put_vector(o.prev_y);
  w.put_vector(o.prev_id);
  w.put_vector(o.follow_id);
  w.put_vector(o.follow_seen);
  w.put(o.disp_sum_all);
  w.put(o.disp_sum_stationary);
  w.put(o.disp_pairs_all);
  w.put(o.disp_pairs_stationary);
  w.put(o.surface);
  w.put_string(c.energy_rows);
  w.put(c.wall_seconds);
  w.put(c.discharge_wall_steps);
  w.put(c.discharge_wall_seconds);
  w.put(fnv1a(w.out.data(), w.out.size()));
  return std::move(w.out);
}

std::optional<Checkpoint> deserialize(const std::string& bytes) {
  if (bytes.size() < sizeof kMagic + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return std::nullopt;
  }
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(bytes.data(), body)) return std::nullopt;
  const std::string payload = bytes.substr(sizeof kMagic, body - sizeof kMagic);
  Reader r(payload);
  Checkpoint c;
  std::uint32_t version = 0;
  std::uint8_t settled = 0;
  auto& s = c.simulation;
  auto& o = c.outputs;
  const bool ok =
      r.get(version) && version == kVersion && r.get_string(c.config_json) && r.get(s.steps) &&
      r.get(s.open_step) && r.get(s.phase) && r.get(settled) && r.get(s.ke_at_opening) &&
      r.get(s.max_landing_speed) && r.get_vector(s.in_flight) && r.get_vector(s.in_flight_since) &&
      r.get(s.max_flight_steps) && r.get(s.next_id) && r.get(s.rng) &&
      for_each_array(s.particles, [&](auto& v) { return r.get_vector(v); }) &&
      r.get_vector(s.walls.x) && r.get_vector(s.walls.y) && r.get_vector(s.walls.radius) &&
      r.get_vector(s.walls.group) && r.get_vector(s.exit_times) && r.get_vector(s.exit_ids) &&
      r.get(o.window_x0) && r.get(o.window_y0) && r.get(o.field_nx) && r.get(o.field_ny) &&
      r.get(o.field_y_top) && r.get_vector(o.field_sum_vy) && r.get_vector(o.field_count) &&
      r.get_vector(o.file_sizes) && r.get_vector(o.file_hashes) && r.get(o.exits_written) &&
      r.get_vector(o.prev_x) && r.get_vector(o.prev_y) && r.get_vector(o.prev_id) &&
      r.get_vector(o.follow_id) && r.get_vector(o.follow_seen) && r.get(o.disp_sum_all) &&
      r.get(o.disp_sum_stationary) && r.get(o.disp_pairs_all) && r.get(o.disp_pairs_stationary) &&
      r.get(o.surface) && r.get_string(c.energy_rows) && r.get(c.wall_seconds) &&
      r.get(c.discharge_wall_steps) && r.get(c.discharge_wall_seconds);
  // Every byte read, a bool that is 0 or 1: a file that serialises back to itself.
  if (!ok || !r.at_end() || settled > 1 || !consistent(c)) return std::nullopt;
  s.settled = settled != 0;
  return c;
}

void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& c) {
  core::write_rotating(dir / "checkpoint.bin", dir / "checkpoint.prev.bin", serialize(c));
}

std::optional<Checkpoint> read_checkpoint_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return deserialize(bytes);
}

std::vector<std::pair<std::string, Checkpoint>> read_checkpoints(const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, Checkpoint>> found;
  for (const char* name : {"checkpoint.bin", "checkpoint.prev.bin"}) {
    if (auto c = read_checkpoint_file(dir / name)) found.emplace_back(name, *std::move(c));
  }
  if (found.empty()) {
    throw std::invalid_argument("RunSiloOptions.resume " + dir.string() +
                                ": no valid checkpoint (checkpoint.bin or checkpoint.prev.bin)");
  }
  return found;
}

Checkpoint read_checkpoint(const std::filesystem::path& dir) {
  return std::move(read_checkpoints(dir).front().second);
}

}  // namespace anomdiff::dem
