// The one table of result fields: the verdict a failed run can carry, the NaN of quantities that
// did not happen, unique names, and the completion log's round trip through the table.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "engine/config/configuration.hpp"
#include "sweep/completion_log.hpp"
#include "sweep/hashing.hpp"
#include "sweep/result_fields.hpp"
#include "sweep_test_support.hpp"

namespace storesep::sweep {
namespace {

using trajectory::TrajectoryResult;
using trajectory::TrajectoryStatus;

// A result whose criteria all held, with `status`.
TrajectoryResult JudgedSafe(TrajectoryStatus status) {
  TrajectoryResult r;
  r.status = status;
  r.message = "m";
  r.history.t_s = {0.0, 0.1};
  r.history.channels = {{"dzeta_m", "m", {0.0, 0.05}}, {"CN", "1", {0.1, 0.2}}};
  r.clearance.evaluated = true;
  r.clearance.min_distance_m = 0.07;
  r.clearance.nearest_component = "P1";
  r.clearance.verdict.safe = true;
  return r;
}

std::string Field(const TrajectoryResult& r, const char* name) { return StringField(ResultRowOf(r), name); }

TEST(ResultFields, NoRunThatFailedIsEverSafe) {
  for (const auto status : trajectory::kAllTrajectoryStatuses) {
    const TrajectoryResult r = JudgedSafe(status);
    const std::string verdict = Field(r, "verdict");
    if (trajectory::IsFinished(status)) {
      EXPECT_EQ(verdict, "safe") << trajectory::TrajectoryStatusName(status);
    } else {
      EXPECT_EQ(verdict, "undetermined") << trajectory::TrajectoryStatusName(status);
      EXPECT_EQ(Field(r, "first_failed_criterion"), "");
    }
  }
  // A failed run that never reached a clearance model is undetermined as well.
  TrajectoryResult never_started;
  never_started.status = TrajectoryStatus::kInvalidInput;
  EXPECT_EQ(Field(never_started, "verdict"), "undetermined");
}

TEST(ResultFields, FinishedRunsAreSafeUnsafeOrWithoutVerdict) {
  TrajectoryResult unsafe = JudgedSafe(TrajectoryStatus::kCollision);
  unsafe.clearance.verdict.safe = false;
  unsafe.clearance.verdict.first_failed = "no_collision";
  EXPECT_EQ(Field(unsafe, "verdict"), "unsafe");
  EXPECT_EQ(Field(unsafe, "first_failed_criterion"), "no_collision");
  TrajectoryResult store_alone = JudgedSafe(TrajectoryStatus::kReachedEndTime);
  store_alone.clearance = {};
  EXPECT_EQ(Field(store_alone, "verdict"), "");
}

TEST(ResultFields, WhatDidNotHappenIsNaNNotZero) {
  TrajectoryResult r = JudgedSafe(TrajectoryStatus::kReachedEndTime);
  r.end_of_stroke.reached = false;
  r.end_of_stroke.t_s = 0.0;
  r.clearance.nearest_component.clear();
  const ResultRow row = ResultRowOf(r);
  for (const char* name : {"end_of_stroke_t_s", "end_of_stroke_w_mps", "miss_distance_m", "collision_t_s"}) {
    EXPECT_TRUE(std::isnan(std::get<double>(row[ResultFieldIndex(name)]))) << name;
  }
  r.history = {};
  EXPECT_TRUE(std::isnan(std::get<double>(ResultRowOf(r)[ResultFieldIndex("max_abs_dtheta_rad")])));
}

TEST(ResultFields, EachEjectorFootHasItsOwnEndOfStrokeColumns) {
  TrajectoryResult r = JudgedSafe(TrajectoryStatus::kReachedEndTime);
  r.end_of_stroke.feet = {{.reached = true, .t_s = 0.04, .w_vertical_mps = 3.5, .w_body_mps = 3.4, .q_radps = 0.3},
                          {.reached = false}};
  const ResultRow row = ResultRowOf(r);
  const auto value = [&](const char* name) { return std::get<double>(row[ResultFieldIndex(name)]); };
  EXPECT_EQ(value("end_of_stroke_foot1_t_s"), 0.04);
  EXPECT_EQ(value("end_of_stroke_foot1_w_vertical_mps"), 3.5);
  EXPECT_EQ(value("end_of_stroke_foot1_w_body_mps"), 3.4);
  EXPECT_EQ(value("end_of_stroke_foot1_q_radps"), 0.3);
  // A foot whose stroke did not end, and feet the release does not have, are NaN.
  EXPECT_TRUE(std::isnan(value("end_of_stroke_foot2_t_s")));
  EXPECT_TRUE(std::isnan(value("end_of_stroke_foot3_w_body_mps")));
  const std::string last_foot = "end_of_stroke_foot" + std::to_string(config::kMaxEjectorFeet) + "_q_radps";
  EXPECT_TRUE(std::isnan(value(last_foot.c_str())));
  EXPECT_THROW(ResultFieldIndex("end_of_stroke_foot" + std::to_string(config::kMaxEjectorFeet + 1) + "_t_s"),
               std::logic_error);
  EXPECT_EQ(TrajectoryResultFields()[ResultFieldIndex("end_of_stroke_foot1_w_vertical_mps")].unit, std::string("m/s"));
}

TEST(ResultFields, NamesAreUniqueAndEveryFieldHasAUnitAndADescription) {
  std::set<std::string> names;
  for (const auto& f : PlanFields()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_GT(std::string(f.description).size(), 10u) << f.name;
  }
  for (const auto& f : TrajectoryResultFields()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_GT(std::string(f.description).size(), 10u) << f.name;
    // Strings carry no unit; every number does ("1" for counts).
    EXPECT_EQ(f.type == FieldType::kString, std::string(f.unit).empty()) << f.name;
  }
}

TEST(CompletionLog, ARecordIsTheResultRowAndTheKeptChannels) {
  const auto folder = testing::ScratchFolder("log_round_trip");
  const auto path = folder / "out.h5.log";
  TrajectoryResult r = JudgedSafe(TrajectoryStatus::kNonfiniteState);
  r.end_of_stroke = {.reached = true, .t_s = 0.05, .w_mps = 3.0, .q_radps = 0.2, .feet = {{.reached = true, .t_s = 0.04}}};
  {
    CompletionLog log(path, 42, 3, RecordBoundsOf(r.history.t_s.size(), {"dzeta_m"}));
    log.Append({2, r}, {"dzeta_m"});
    log.Flush(true);
  }
  const auto index = IndexCompletionLog(path, RecordBoundsOf(r.history.t_s.size(), {"dzeta_m"}));
  ASSERT_TRUE(index);
  EXPECT_EQ(index->logged, 1u);
  std::ifstream in(path, std::ios::binary);
  const LoggedRun logged = ReadLoggedRun(in, *index, index->offset_of_run[2], path.string());
  EXPECT_EQ(logged.run_id, 2u);
  const ResultRow expected = ResultRowOf(r);
  ASSERT_EQ(logged.fields.size(), expected.size());
  for (std::size_t f = 0; f < expected.size(); ++f) {
    const auto* number = std::get_if<double>(&expected[f]);
    if (number && std::isnan(*number)) {
      EXPECT_TRUE(std::isnan(std::get<double>(logged.fields[f]))) << TrajectoryResultFields()[f].name;
    } else {
      EXPECT_EQ(logged.fields[f], expected[f]) << TrajectoryResultFields()[f].name;
    }
  }
  EXPECT_TRUE(RowIsFailure(logged.fields));
  ASSERT_EQ(logged.history.channels.size(), 1u);
  EXPECT_EQ(logged.history.channels[0].name, "dzeta_m");
  EXPECT_EQ(logged.history.channels[0].values, r.history.channels[0].values);
}

// The largest record a study can log fits its bound: every string field at its limit (a message of
// 100 kB is cut to kMaxResultTextBytes at a character boundary), every sample of the grid.
TEST(CompletionLog, TheLargestRecordOfAStudyFitsItsBound) {
  const auto folder = testing::ScratchFolder("log_largest_record");
  const auto path = folder / "out.h5.log";
  constexpr std::size_t kSamples = 5000;
  const std::vector<std::string> channels = {"dzeta_m", "CN", "dzeta_m"};
  TrajectoryResult r = JudgedSafe(TrajectoryStatus::kCollision);
  std::string message;
  while (message.size() < 100'000) message += "\xC3\xA9t\xC3\xA9 ";  // "été ": two-byte characters
  r.message = message;
  r.clearance.nearest_component = std::string(20'000, 'P');
  r.clearance.collision = true;
  r.clearance.collision_component = std::string(20'000, 'W');
  r.history.t_s.assign(kSamples, 0.5);
  r.history.channels = {{"dzeta_m", "m", std::vector<double>(kSamples, 1.0)}, {"CN", "1", std::vector<double>(kSamples, 2.0)}};
  const RecordBounds bounds = RecordBoundsOf(kSamples, channels);
  {
    CompletionLog log(path, 42, 3, bounds);
    log.Append({1, r}, channels);
    log.Flush(true);
  }
  const auto index = IndexCompletionLog(path, bounds);
  ASSERT_TRUE(index);
  EXPECT_EQ(index->logged, 1u);
  // Header 40 bytes, record overhead 32: the payload is within the bound, which is loose only by the
  // four string fields named from enums (status, field evaluation, verdict, first failed criterion).
  const std::uint64_t payload = index->valid_bytes - 40 - 32;
  EXPECT_LE(payload, bounds.run_payload_bytes);
  EXPECT_GE(payload + 4 * kMaxResultTextBytes, bounds.run_payload_bytes);
  std::ifstream in(path, std::ios::binary);
  const LoggedRun logged = ReadLoggedRun(in, *index, index->offset_of_run[1], path.string());
  const std::string logged_message = StringField(logged.fields, field_name::kMessage);
  EXPECT_LE(logged_message.size(), kMaxResultTextBytes);
  // 4093 bytes (the limit less "...") end inside an "é" (6-byte units "été "): the cut backs off to 4092.
  EXPECT_EQ(logged_message, message.substr(0, 4092) + "...");
  EXPECT_EQ(logged.history.channels.size(), 3u);

  // A run with more samples than the study's grid would be a bug of the bound's derivation: loud.
  r.history.t_s.resize(3 * kSamples, 0.6);
  for (auto& channel : r.history.channels) channel.values.resize(3 * kSamples, 3.0);
  CompletionLog log(path, 42, 3, bounds);
  EXPECT_THROW(log.Append({2, r}, channels), std::logic_error);
}

// A size field above what a record of the study can be (here 15 GiB) is damage, read as the end of
// the valid log like a torn record, and never allocated (main allocated up to 16 GiB).
TEST(CompletionLog, ARecordSizeAboveTheBoundEndsTheValidLog) {
  const auto folder = testing::ScratchFolder("log_record_size");
  const auto path = folder / "out.h5.log";
  const TrajectoryResult r = JudgedSafe(TrajectoryStatus::kReachedEndTime);
  const RecordBounds bounds = RecordBoundsOf(r.history.t_s.size(), {"dzeta_m"});
  {
    CompletionLog log(path, 42, 3, bounds);
    log.Append({0, r}, {"dzeta_m"});
    log.Append({2, r}, {"dzeta_m"});
    log.Flush(true);
  }
  const auto intact = std::filesystem::file_size(path);
  {
    const std::uint64_t header[3] = {0x52554e5245434f52ull, 1, std::uint64_t{15} << 30};
    std::ofstream log(path, std::ios::binary | std::ios::app);
    log.write(reinterpret_cast<const char*>(header), sizeof header);
    log << std::string(4096, 'x');
  }
  const auto index = IndexCompletionLog(path, bounds);
  ASSERT_TRUE(index);
  EXPECT_EQ(index->logged, 2u);
  EXPECT_EQ(index->offset_of_run[1], -1);
  EXPECT_EQ(index->valid_bytes, intact);
  // One byte above the bound is as bad as 15 GiB; the bound itself is accepted.
  {
    CompletionLog reopened(path, 42, 3, bounds);  // cuts the damaged tail
  }
  EXPECT_EQ(std::filesystem::file_size(path), intact);
  const RecordBounds tight{.run_payload_bytes = index->bounds.run_payload_bytes, .flow_payload_bytes = 0};
  EXPECT_EQ(IndexCompletionLog(path, tight)->logged, 2u);
  const std::uint64_t record = (intact - 40) / 2 - 32;
  EXPECT_EQ(IndexCompletionLog(path, {.run_payload_bytes = record, .flow_payload_bytes = 0})->logged, 2u);
  EXPECT_EQ(IndexCompletionLog(path, {.run_payload_bytes = record - 1, .flow_payload_bytes = 0})->logged, 0u);
}

// A record whose checksum holds but whose array count n makes n * 8 wrap (n = 2^61 + 1: n * 8 = 8
// mod 2^64, exactly the 8 bytes left after it) is damage like a torn record: it ends the valid log
// when the log is indexed, and read back on its own it is an error, never an allocation of 2^61
// doubles or a read past the payload. A count that multiplies checked against the bytes left passed
// it (and std::vector threw length_error).
TEST(CompletionLog, AnArrayCountWhoseBytesWrapEndsTheValidLog) {
  const auto folder = testing::ScratchFolder("log_wrapping_count");
  const auto path = folder / "out.h5.log";
  TrajectoryResult r = JudgedSafe(TrajectoryStatus::kReachedEndTime);
  const RecordBounds bounds = RecordBoundsOf(r.history.t_s.size(), {"dzeta_m"});
  {
    CompletionLog log(path, 42, 3, bounds);
    log.Append({0, r}, {"dzeta_m"});
    log.Flush(true);
  }
  const auto intact = std::filesystem::file_size(path);
  // A run without history: its payload ends with the time count, then the channel count (0).
  r.history = {};
  std::vector<unsigned char> payload;
  {
    const auto other = folder / "other.h5.log";
    {
      CompletionLog log(other, 42, 3, bounds);
      log.Append({1, r}, {"dzeta_m"});
      log.Flush(true);
    }
    std::ifstream in(other, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint64_t size = 0;
    std::memcpy(&size, bytes.data() + 40 + 16, 8);
    ASSERT_EQ(bytes.size(), 40 + 32 + size);
    payload.assign(bytes.begin() + 40 + 24, bytes.begin() + 40 + 24 + static_cast<std::ptrdiff_t>(size));
  }
  std::uint64_t count = 0;
  std::memcpy(&count, payload.data() + payload.size() - 16, 8);
  ASSERT_EQ(count, 0u);  // the time count where this test expects it
  count = (std::uint64_t{1} << 61) + 1;
  ASSERT_EQ(count * 8, 8u);  // wraps to the 8 bytes that follow it
  std::memcpy(payload.data() + payload.size() - 16, &count, 8);
  const std::uint64_t fields[3] = {0x52554e5245434f52ull, 1, payload.size()};  // "RUNRECOR", run 1
  const std::uint64_t hash = HashBytes(payload.data(), payload.size(), HashBytes(fields, sizeof fields));
  {
    std::ofstream log(path, std::ios::binary | std::ios::app);
    log.write(reinterpret_cast<const char*>(fields), sizeof fields);
    log.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
    log.write(reinterpret_cast<const char*>(&hash), 8);
  }
  const auto index = IndexCompletionLog(path, bounds);
  ASSERT_TRUE(index);
  EXPECT_EQ(index->logged, 1u);
  EXPECT_EQ(index->offset_of_run[1], -1);
  EXPECT_EQ(index->valid_bytes, intact);
  // Read back directly (as if an index had accepted it): a clean error naming the record.
  std::ifstream in(path, std::ios::binary);
  EXPECT_THROW(ReadLoggedRun(in, *index, static_cast<std::int64_t>(intact), path.string()), std::runtime_error);
  {
    CompletionLog reopened(path, 42, 3, bounds);  // cuts the damaged tail
  }
  EXPECT_EQ(std::filesystem::file_size(path), intact);
}

TEST(CompletionLog, ALogOfAnotherVersionIsRefusedWithAMessage) {
  const auto folder = testing::ScratchFolder("log_other_version");
  const auto path = folder / "out.h5.log";
  std::ofstream(path, std::ios::binary) << std::string("SSEPLOG2") << std::string(32, '\0');
  try {
    IndexCompletionLog(path, RecordBoundsOf(0, {}));
    FAIL() << "a version-2 log was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("another storesep version"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace storesep::sweep
