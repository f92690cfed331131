#pragma once
// Refraction tables by eye height for a camera that moves. Real-time hosts (non-blocking get) quantise the eye
// height to steps of 0.25% (the sea horizon's dip, ~sqrt(h), then moves by at most 0.06%), build each step once
// on a worker thread, keep it (least recently used first out) and take the nearest finished table while a new
// one builds: no hitch. Offline rendering (blocking get) builds the exact eye height before the frame.
#include <condition_variable>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "morgana/atmosphere/profile.hpp"
#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/non_copyable.hpp"

namespace morgana::atmosphere {

inline constexpr double kEyeHeightStep = 0.0025;  // relative
// A finished table this close in height (relative) stands in while the exact step builds: 5% moves the dip by
// 2.5%, a tenth of a pixel at a 20 deg view. Farther (a camera that jumps), the frame waits for its own. The ocean
// accepts tables this far off (ocean_surface_pass.hpp).
inline constexpr double kNearbyEyeHeight = 0.05;
inline constexpr std::size_t kTableLibrarySize = 64;

class MORGANA_API TableLibrary : NonCopyable {
 public:
  TableLibrary();
  ~TableLibrary();  // stops the worker after the build in progress

  // The eye height a table is built for (m): the nearest step of kEyeHeightStep.
  static double quantized_height(double eye_height_m);

  // The profile and every setting but the observer height; tables of other inputs are dropped.
  void set_inputs(const Profile& profile, const TableSettings& settings);
  // Blocking: the table at exactly this eye height, built now when missing. Non-blocking: the table at the
  // quantised eye height; when missing, the worker is asked for it and the finished table nearest in height is
  // returned meanwhile if it is within kNearbyEyeHeight (else this builds it now). Build errors rethrow here.
  std::shared_ptr<const RefractionTable> get(double eye_height_m, bool blocking);
  // The non-blocking get's own table (at the quantised height), waiting for it to be built.
  std::shared_ptr<const RefractionTable> wait_quantized(double eye_height_m);
  // Waits until the worker has built everything asked of it.
  void wait_idle();

  int builds() const;
  bool building() const;

 private:
  struct Entry {
    double height_m;
    std::shared_ptr<const RefractionTable> table;
  };
  std::shared_ptr<const RefractionTable> find_or_build(double height_m, bool blocking);
  std::shared_ptr<const RefractionTable> find_locked(double height_m);
  void build_locked(std::unique_lock<std::mutex>& lock, double height_m, bool background);
  void run_worker();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::string key_;
  Profile profile_;
  TableSettings settings_;
  std::list<Entry> entries_;  // most recently used first
  std::optional<double> requested_m_;  // what the worker builds next (the latest request wins)
  std::optional<double> in_progress_m_;
  std::string error_;
  int builds_ = 0;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace morgana::atmosphere
