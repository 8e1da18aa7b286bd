// Checkpoint container and SPH state: exact round trips, refusal of every damaged file, and
// restarts that continue bitwise.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/io/checkpoint_file.hpp"
#include "kinsph/solvers/io/crc32.hpp"
#include "kinsph/solvers/io/sph_checkpoint.hpp"

using namespace kinsph;
using namespace kinsph::io;

namespace {

std::string scratch(const std::string& name) {
  const std::string dir = std::string(KINSPH_BINARY_DIR) + "/tests/checkpoint_scratch";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

CheckpointData sample() {
  CheckpointData d;
  d.text["param.dt"] = "0.03";
  d.text["empty"] = "";
  d.reals["bits"] = {0.1, -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN(), 1e308};
  d.reals["none"] = {};
  d.integers["ids"] = {0, 1, std::numeric_limits<std::uint64_t>::max()};
  return d;
}

// The refusal must be a typed error naming the parameter "checkpoint", with a reason.
void expect_refused(std::span<const std::uint8_t> bytes, const std::string& reason) {
  try {
    (void)decode_checkpoint(bytes, "damaged.ckpt");
    FAIL("accepted a damaged checkpoint (" << reason << ")");
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter() == "checkpoint");
    const std::string what = e.what();
    CHECK(what.find("damaged.ckpt") != std::string::npos);
    CHECK(what.find(reason) != std::string::npos);
  }
}

SphOptions small_options(IntegratorKind integrator, PilotWidths pilot = PilotWidths::fixed) {
  SphOptions o;
  o.N = 200;
  o.H = 0.5;
  o.integrator = integrator;
  o.dt = 0.01;
  o.tol = 1e-5;
  o.pilot = pilot;
  return o;
}

void require_same_state(const SphSolver& a, const SphSolver& b) {
  REQUIRE(a.time() == b.time());
  REQUIRE(a.steps() == b.steps());
  REQUIRE(a.rejected_steps() == b.rejected_steps());
  REQUIRE(a.next_step_size() == b.next_step_size());
  const ParticleStore& p = a.particles();
  const ParticleStore& q = b.particles();
  REQUIRE(p.size() == q.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    REQUIRE(p.id[k] == q.id[k]);
    REQUIRE(std::bit_cast<std::uint64_t>(p.x[k]) == std::bit_cast<std::uint64_t>(q.x[k]));
    REQUIRE(std::bit_cast<std::uint64_t>(p.y[k]) == std::bit_cast<std::uint64_t>(q.y[k]));
    REQUIRE(std::bit_cast<std::uint64_t>(p.z[k]) == std::bit_cast<std::uint64_t>(q.z[k]));
    REQUIRE(std::bit_cast<std::uint64_t>(p.h()[k]) == std::bit_cast<std::uint64_t>(q.h()[k]));
    REQUIRE(std::bit_cast<std::uint64_t>(p.cos_support()[k]) == std::bit_cast<std::uint64_t>(q.cos_support()[k]));
  }
  const Eigen::Matrix3d ua = a.second_moment(), ub = b.second_moment();
  for (int i = 0; i < 9; ++i) REQUIRE(ua.data()[i] == ub.data()[i]);
}

// A payload given a valid header and checksum (as the fuzz target's second mode does), so only
// the record decoder stands between it and the caller.
void append(std::vector<std::uint8_t>& out, const void* p, std::size_t n) {
  const std::size_t at = out.size();
  out.resize(at + n);
  if (n) std::memcpy(out.data() + at, p, n);
}

std::vector<std::uint8_t> wrap(std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out;
  const std::uint32_t version = checkpoint_format_version, reserved = 0;
  const std::uint64_t size = payload.size();
  auto put = [&](const void* p, std::size_t n) { append(out, p, n); };
  put(checkpoint_magic, 8);
  put(&version, 4);
  put(&reserved, 4);
  put(&size, 8);
  put(payload.data(), payload.size());
  const std::uint32_t crc = crc32(out);
  put(&crc, 4);
  return out;
}

}  // namespace

TEST_CASE("CRC-32 matches the standard check values") {
  // The check value of the IEEE CRC-32 catalogue entry, and two values every zlib gives.
  const std::string nine = "123456789";
  CHECK(crc32({reinterpret_cast<const std::uint8_t*>(nine.data()), nine.size()}) == 0xCBF43926u);
  CHECK(crc32({}) == 0u);
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  const std::span<const std::uint8_t> fb{reinterpret_cast<const std::uint8_t*>(fox.data()), fox.size()};
  CHECK(crc32(fb) == 0x414FA339u);
  // Checksumming in two pieces gives the same as in one.
  CHECK(crc32(fb.subspan(10), crc32(fb.first(10))) == 0x414FA339u);
}

TEST_CASE("the container round-trips every value bit for bit") {
  const CheckpointData d = sample();
  const auto bytes = encode_checkpoint(d);
  const CheckpointData e = decode_checkpoint(bytes, "x");
  CHECK(e.text == d.text);
  CHECK(e.integers == d.integers);
  REQUIRE(e.reals.size() == d.reals.size());
  for (const auto& [name, v] : d.reals) {
    const auto& w = e.reals.at(name);
    REQUIRE(w.size() == v.size());
    for (std::size_t k = 0; k < v.size(); ++k) CHECK(std::bit_cast<std::uint64_t>(w[k]) == std::bit_cast<std::uint64_t>(v[k]));
  }
  // The documented header: magic, version 2, reserved 0, payload length = size − 28.
  CHECK(std::string(bytes.begin(), bytes.begin() + 8) == "KINSPHCK");
  CHECK(bytes[8] == 2);
  std::uint64_t payload = 0;
  std::memcpy(&payload, bytes.data() + 16, 8);
  CHECK(payload == bytes.size() - 28);
}

TEST_CASE("every truncation, every flipped byte, extra bytes and another version are refused") {
  const auto bytes = encode_checkpoint(sample());
  // Any prefix: shorter than header + checksum, or shorter than the header's payload length.
  for (std::size_t n = 0; n < bytes.size(); ++n) expect_refused({bytes.data(), n}, "truncated");
  // A single flipped bit anywhere: CRC-32 detects every 1-bit error; header bytes fail earlier.
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    auto bad = bytes;
    bad[k] ^= 0x10;
    try {
      (void)decode_checkpoint(bad, "damaged.ckpt");
      FAIL("flipped byte " << k << " accepted");
    } catch (const InvalidArgument& e) {
      CHECK(e.parameter() == "checkpoint");
    }
  }
  auto longer = bytes;
  longer.push_back(0);
  expect_refused(longer, "trailing bytes");
  // Versions outside 1..2 (a newer writer's, or none), even with a valid checksum.
  for (const std::uint8_t version : {std::uint8_t{0}, std::uint8_t{3}}) {
    auto other_version = bytes;
    other_version[8] = version;
    const std::uint32_t crc = crc32({other_version.data(), other_version.size() - 4});
    std::memcpy(other_version.data() + other_version.size() - 4, &crc, 4);
    expect_refused(other_version, "format version " + std::to_string(version) + ", but this build reads versions 1 to 2");
  }
  auto not_ours = bytes;
  not_ours[0] = 'X';
  expect_refused(not_ours, "not a kinsph checkpoint");
  auto flipped = bytes;
  flipped[40] ^= 1;
  expect_refused(flipped, "CRC-32");
}

TEST_CASE("a well-checksummed payload with bad records is refused, not half-read") {
  // Payloads built by hand, wrapped with a valid header and checksum.
  auto record = [](std::uint8_t kind, const std::string& name, std::uint64_t count, std::size_t data_bytes) {
    std::vector<std::uint8_t> r;
    const auto n = static_cast<std::uint32_t>(name.size());
    append(r, &kind, 1);
    append(r, &n, 4);
    append(r, name.data(), name.size());
    append(r, &count, 8);
    r.resize(r.size() + data_bytes, 0);
    return r;
  };
  expect_refused(wrap(record(2, "a", 3, 16)), "runs past the end");           // 3 doubles, 2 present
  expect_refused(wrap(record(2, "a", std::uint64_t{1} << 62, 0)), "impossible size");  // count·8 overflows
  expect_refused(wrap(record(9, "a", 0, 0)), "unknown kind 9");
  expect_refused(wrap(record(1, "", 0, 0)), "empty name");
  auto twice = record(1, "a", 1, 1);
  const auto again = record(1, "a", 1, 1);
  twice.insert(twice.end(), again.begin(), again.end());
  expect_refused(wrap(twice), "appears twice");
  auto cut_name = record(1, "abc", 0, 0);
  cut_name.resize(7);  // kind + length + 2 of the 3 name bytes
  expect_refused(wrap(cut_name), "runs past the end");
  // And the well-formed record decodes.
  CHECK(decode_checkpoint(wrap(record(3, "n", 1, 8)), "ok").integers.at("n") == std::vector<std::uint64_t>{0});
}

TEST_CASE("an interrupted atomic write leaves the previous file intact") {
  const std::string path = scratch("atomic.ckpt");
  CheckpointData first = sample();
  first.text["which"] = "first";
  write_checkpoint(path, first);
  CheckpointData second = sample();
  second.text["which"] = "second";
  second.reals["big"] = std::vector<double>(10000, 1.0);
  struct Interrupted {};
  bool partial_seen = false;
  try {
    write_checkpoint(path, second, [&](const std::string& tmp) {
      // Half of the new file is on disk beside the old one, and the old one still reads.
      partial_seen = std::filesystem::file_size(tmp) == encode_checkpoint(second).size() / 2;
      CHECK(read_checkpoint(path).text.at("which") == "first");
      throw Interrupted{};
    });
  } catch (const Interrupted&) {
  }
  CHECK(partial_seen);
  CHECK(read_checkpoint(path).text.at("which") == "first");
  // The torn temporary file itself is refused.
  CHECK_THROWS_AS(read_checkpoint(path + ".tmp"), InvalidArgument);
  write_checkpoint(path, second);
  CHECK(read_checkpoint(path).text.at("which") == "second");
  CHECK_THROWS_AS(read_checkpoint(scratch("missing.ckpt")), InvalidArgument);
}

TEST_CASE("an SPH restart continues bitwise for every integrator") {
  struct Case {
    IntegratorKind integrator;
    PilotWidths pilot;
    WidthMode width;
  };
  for (const Case c : {Case{IntegratorKind::euler, PilotWidths::fixed, WidthMode::adaptive},
                       Case{IntegratorKind::heun, PilotWidths::previous, WidthMode::adaptive},
                       Case{IntegratorKind::rk4, PilotWidths::fixed, WidthMode::fixed},
                       Case{IntegratorKind::rk4, PilotWidths::lagged, WidthMode::adaptive},  // ψ travels too
                       Case{IntegratorKind::heun, PilotWidths::bingham, WidthMode::adaptive},
                       Case{IntegratorKind::adaptive, PilotWidths::fixed, WidthMode::adaptive}}) {
    CAPTURE(to_string(c.integrator));
    SphOptions o = small_options(c.integrator, c.pilot);
    o.width = c.width;
    const DoiModel model{6.0, Flow::elongation(1.5)};
    SphSolver original(model, o);
    original.on_warning = {};
    original.advance_to(0.05);
    const std::string path = scratch("sph.ckpt");
    CheckpointData data;
    put_sph_state(original, data);
    write_checkpoint(path, data);

    SphSolver restarted(model, o);
    restarted.on_warning = {};
    restore_sph_state(restarted, read_checkpoint(path));
    require_same_state(original, restarted);
    // Adaptive: the FSAL rates and the next step size travel too, or the next step would differ.
    for (double t : {0.07, 0.1}) {
      original.advance_to(t);
      restarted.advance_to(t);
    }
    require_same_state(original, restarted);
  }
}

TEST_CASE("a format-1 SPH checkpoint (with saved positions x0, y0, z0 and cos 2h) restores bitwise") {
  const DoiModel model{6.0, Flow::elongation(1.5)};
  const SphOptions o = small_options(IntegratorKind::heun, PilotWidths::previous);
  SphSolver original(model, o);
  original.on_warning = {};
  original.advance_to(0.05);
  CheckpointData data;
  put_sph_state(original, data);
  // Format 2 stores neither the unused saved positions nor the derived cos(2h).
  for (const char* gone : {"sph.store.x0", "sph.store.y0", "sph.store.z0", "sph.store.cos_support"})
    CHECK(data.reals.count(gone) == 0);
  // Format 1 as it was written: those four arrays beside the rest, and version 1 in the header.
  const ParticleStore& p = original.particles();
  data.reals["sph.store.x0"] = std::vector<double>(p.x.begin(), p.x.end());
  data.reals["sph.store.y0"] = std::vector<double>(p.y.begin(), p.y.end());
  data.reals["sph.store.z0"] = std::vector<double>(p.z.begin(), p.z.end());
  data.reals["sph.store.cos_support"] = std::vector<double>(p.cos_support().begin(), p.cos_support().end());
  auto bytes = encode_checkpoint(data);
  bytes[8] = 1;
  const std::uint32_t crc = crc32({bytes.data(), bytes.size() - 4});
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);

  SphSolver restarted(model, o);
  restarted.on_warning = {};
  restore_sph_state(restarted, decode_checkpoint(bytes, "format1.ckpt"));
  require_same_state(original, restarted);
  original.advance_to(0.1);
  restarted.advance_to(0.1);
  require_same_state(original, restarted);
}

TEST_CASE("a checkpoint of other options or a damaged state is refused") {
  const DoiModel model{6.0, Flow::elongation(1.5)};
  SphOptions o = small_options(IntegratorKind::euler);
  SphSolver solver(model, o);
  CheckpointData data;
  put_sph_state(solver, data);

  SphOptions other = o;
  other.dt = 0.02;
  SphSolver different(model, other);
  try {
    restore_sph_state(different, data);
    FAIL("restored into a solver with another dt");
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter() == "checkpoint");
    CHECK(std::string(e.what()).find("dt=") != std::string::npos);
  }
  SphSolver other_model({6.0, Flow::shear(1.5)}, o);
  CHECK_THROWS_AS(restore_sph_state(other_model, data), InvalidArgument);
  // The step rule is part of the run: a checkpoint of equal steps in multiples of 2 restores only
  // into a solver with the same multiple.
  SphOptions multiple = o;
  multiple.auto_step = true;
  multiple.step_multiple = 2;
  SphSolver with_multiple(model, multiple);
  CheckpointData multiple_data;
  put_sph_state(with_multiple, multiple_data);
  SphOptions no_multiple = multiple;
  no_multiple.step_multiple = 0;
  SphSolver without_multiple(model, no_multiple);
  CHECK_THROWS_WITH_AS(restore_sph_state(without_multiple, multiple_data), doctest::Contains("step-multiple=2"),
                       InvalidArgument);
  SphSolver same_multiple(model, multiple);
  CHECK_NOTHROW(restore_sph_state(same_multiple, multiple_data));

  auto broken = data;
  broken.reals["sph.store.x"][3] = 2.0;  // off the sphere
  try {
    restore_sph_state(solver, broken);
    FAIL("restored an off-sphere position");
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter().find("state.store") == 0);
  }
  auto missing = data;
  missing.reals.erase("sph.rates.0.x");
  CHECK_THROWS_AS(restore_sph_state(solver, missing), InvalidArgument);
  auto short_array = data;
  short_array.reals["sph.store.h"].pop_back();
  CHECK_THROWS_AS(restore_sph_state(solver, short_array), InvalidArgument);
  auto repeated_id = data;
  repeated_id.integers["sph.store.id"][1] = repeated_id.integers["sph.store.id"][0];
  CHECK_THROWS_AS(restore_sph_state(solver, repeated_id), InvalidArgument);
  // A refused restore leaves the solver as it was.
  CHECK(solver.time() == 0.0);
  CHECK(solver.particles().x[3] == data.reals["sph.store.x"][3]);
}

TEST_CASE("the fuzz corpus replays: every input decodes or is refused as a checkpoint") {
  // Crash inputs found by tools/fuzz/fuzz_checkpoint go into tools/fuzz/corpus/checkpoint/ and
  // become regression cases here. Byte 0 picks the mode as in the fuzz target.
  const std::filesystem::path dir = std::filesystem::path(KINSPH_SOURCE_DIR) / "tools/fuzz/corpus/checkpoint";
  int inputs = 0, decoded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (raw.empty()) continue;
    ++inputs;
    const std::span<const std::uint8_t> rest(raw.data() + 1, raw.size() - 1);
    const auto bytes = (raw[0] & 1u) ? wrap(rest) : std::vector<std::uint8_t>(rest.begin(), rest.end());
    try {
      const CheckpointData d = decode_checkpoint(bytes, entry.path().string());
      ++decoded;
      CHECK(decode_checkpoint(encode_checkpoint(d), "again").text == d.text);
    } catch (const InvalidArgument& e) {
      CHECK(e.parameter() == "checkpoint");
    }
  }
  CHECK(inputs >= 2);
  CHECK(decoded >= 2);  // the two seeds are real checkpoints
}
