#include "morgana/ocean/ocean_waves.hpp"

#include <memory>

#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/frame_loop.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/spirv/ocean_spectrum_comp.h"

namespace morgana::ocean {

namespace {
constexpr VkDescriptorType kSpectrumBindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                                  VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
constexpr std::uint32_t kGroupSize = 64;  // local_size_x of ocean_spectrum.comp
constexpr std::uint64_t kTexelBytes = 4 * sizeof(float);
constexpr VkFormat kFieldFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
// Everything that changes the mode records (the choppiness is a push constant).
bool same_sea(const OceanWavesSettings& a, const OceanWavesSettings& b) {
  const SpectrumParams &p = a.spectrum, &q = b.spectrum;
  return p.kind == q.kind && p.wind_speed_mps == q.wind_speed_mps && p.fetch_km == q.fetch_km &&
         p.wind_direction_rad == q.wind_direction_rad && p.depth_m == q.depth_m &&
         p.cutoff_wavenumber == q.cutoff_wavenumber && a.size == b.size && a.cascade_count == b.cascade_count &&
         a.largest_patch_m == b.largest_patch_m && a.patch_ratio == b.patch_ratio && a.seed == b.seed;
}
}  // namespace

WaveAmplitudes wave_amplitudes(const OceanWavesSettings& settings) {
  WaveAmplitudes sea{Spectrum(settings.spectrum), {}, {}};
  require_range("largest patch (m)", settings.largest_patch_m, 0.1, 1e5);
  sea.cascades = make_cascades(settings.size, settings.largest_patch_m, settings.cascade_count, settings.patch_ratio);
  for (const Cascade& cascade : sea.cascades)
    sea.h0.push_back(initial_amplitudes(sea.spectrum, cascade, settings.seed));
  return sea;
}

OceanWaves::OceanWaves(Context& ctx)
    : ctx_(ctx),
      fft_(ctx),
      spectrum_pipeline_(create_compute_pipeline(ctx, spirv(morgana_spirv_ocean_spectrum_comp), kSpectrumBindings,
                                                 sizeof(OceanSpectrumPush))) {}

OceanWaves::~OceanWaves() {
  for (FieldSlot& slot : fields_) destroy(ctx_, slot.image);
  destroy(ctx_, modes_);
  destroy(ctx_, spectrum_pipeline_);
}

bool OceanWaves::set(const OceanWavesSettings& settings) {
  require_range("choppiness", settings.choppiness, 0, 4);
  if (has_settings_ && same_sea(settings, settings_)) {
    if (settings.choppiness != choppiness_) ++generation_;
    choppiness_ = settings.choppiness;
    settings_ = settings;
    return false;
  }
  const WaveAmplitudes sea = wave_amplitudes(settings);
  set_amplitudes(sea.spectrum, sea.cascades, sea.h0, settings.choppiness);
  settings_ = settings;
  has_settings_ = true;
  return true;
}

void OceanWaves::set_amplitudes(const Spectrum& spectrum, const std::vector<Cascade>& cascades,
                                const std::vector<std::vector<std::complex<double>>>& h0, double choppiness) {
  require_range("cascade count", double(cascades.size()), 1, 4);
  require_range("choppiness", choppiness, 0, 4);
  if (h0.size() != cascades.size()) throw Error("OceanWaves::set_amplitudes: one h0 per cascade expected");
  ++generation_;
  const std::uint32_t n = cascades.front().size;
  std::vector<OceanMode> modes;
  OceanWavesOutputs outputs;
  outputs.size = n;
  outputs.cascade_count = std::uint32_t(cascades.size());
  outputs.total_slope_variance = spectrum.slope_variance();
  outputs.unresolved_slope_variance = outputs.total_slope_variance;
  SpectrumParams downwind = spectrum.params();
  downwind.wind_direction_rad = 0;  // the same sea with the wind along +x: variances along / across the wind
  const Spectrum wind_frame(downwind);
  outputs.unresolved_slope_variance_wind = wind_frame.slope_variance();
  outputs.wind_direction_rad = spectrum.params().wind_direction_rad;
  outputs.cascades = cascades;
  for (std::size_t c = 0; c < cascades.size(); ++c) {
    if (cascades[c].size != n) throw InputError("cascades: all cascades must have the same size");
    const std::vector<OceanMode> records = make_mode_records(spectrum, cascades[c], h0[c]);
    modes.insert(modes.end(), records.begin(), records.end());
    const SlopeVariance resolved = resolved_slope_variance(spectrum, cascades[c]);
    outputs.patch_m.push_back(cascades[c].patch_m);
    outputs.resolved_slope_variance.push_back(resolved);
    outputs.unresolved_slope_variance.x -= resolved.x;
    outputs.unresolved_slope_variance.y -= resolved.y;
    const SlopeVariance resolved_wind = resolved_slope_variance(wind_frame, cascades[c]);
    outputs.resolved_slope_variance_wind.push_back(resolved_wind);
    outputs.unresolved_slope_variance_wind.x -= resolved_wind.x;
    outputs.unresolved_slope_variance_wind.y -= resolved_wind.y;
  }
  fft_.configure(n, 2 * std::uint32_t(cascades.size()));
  // Frames in flight may still read the previous records: a new buffer, the old one goes once they completed.
  if (modes_.buffer) ctx_.frames().release_later([ctx = &ctx_, old = modes_]() mutable { destroy(*ctx, old); });
  modes_ = create_buffer(ctx_, modes.size() * sizeof(OceanMode), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                         Memory::device_local);
  pending_modes_ = std::move(modes);
  cascades_ = cascades;
  choppiness_ = choppiness;
  outputs_ = std::move(outputs);
  has_settings_ = false;  // set() records its settings after this
}

OceanWavesOutputs OceanWaves::add(graph::Graph& g, double time_s) {
  using namespace graph;
  if (cascades_.empty()) throw Error("OceanWaves::add: set() was not called");
  const OceanSpectrumPush push = make_spectrum_push(cascades_, time_s, choppiness_);
  const std::uint32_t n = outputs_.size, cascade_count = outputs_.cascade_count, plane_count = 2 * cascade_count;
  const std::uint64_t plane_bytes = std::uint64_t(n) * n * kTexelBytes;
  const std::uint64_t frame = ctx_.frames().frame().index;
  const ImageDesc field_desc{n, n, uint32_t(kFieldFormat), 1, plane_count};
  const ImportState sampled{kLayoutShaderReadOnly, kStageVertexShader | kStageFragmentShader, kAccessShaderSampledRead};
  // A cache: its passes are culled when nothing in this frame samples it.
  const ImportState kept_for_views{kLayoutShaderReadOnly, kStageVertexShader | kStageFragmentShader,
                                   kAccessShaderSampledRead, false};
  OceanWavesOutputs outputs = outputs_;

  // Another view of this frame at this time: its field is already computed.
  for (const FieldSlot& slot : fields_)
    if (slot.frame == frame && slot.time_s == time_s && slot.generation == generation_) {
      field_handle_ = g.import_image("ocean field", field_desc, sampled, sampled);
      bound_field_ = &slot;
      reused_ = true;
      outputs.field = field_handle_;
      return outputs;
    }
  reused_ = false;
  // A slot no frame in flight reads (or a new one).
  FieldSlot* slot = nullptr;
  for (FieldSlot& s : fields_)
    if (s.frame != frame && ctx_.frames().completed(s.frame)) slot = &s;
  if (!slot) slot = &fields_.emplace_back();
  if (slot->image.ref.extent.width != n || slot->image.ref.layers != plane_count) {
    if (slot->image.ref.image)
      ctx_.frames().release_later([ctx = &ctx_, old = slot->image]() mutable { destroy(*ctx, old); });
    slot->image = create_image(ctx_, {{n, n}, kFieldFormat, VK_IMAGE_USAGE_SAMPLED_BIT, 1, plane_count});
  }
  // Valid for other views only once its copy pass has been recorded (not culled).
  *slot = {slot->image, frame, generation_, -1.0};
  bound_field_ = slot;
  const std::size_t slot_index = std::size_t(slot - fields_.data());
  const std::uint64_t generation = generation_;

  const ImportState read{kLayoutUndefined, kStageComputeShader, kAccessNone};
  const ImportState left_for_later{kLayoutUndefined, kStageComputeShader, kAccessNone, false};  // culled if unread
  const bool upload = !pending_modes_.empty();
  modes_handle_ = g.import_buffer("ocean modes", {modes_.size}, upload ? ImportState{} : read, left_for_later);
  BufferHandle modes = modes_handle_;
  if (upload)
    g.add_pass(
        "ocean modes upload", PassKind::Transfer,
        [&](PassBuilder& b) { modes = b.write(modes_handle_, Use::TransferDst); },
        [this, destination = modes_handle_,
         records = std::make_shared<const std::vector<OceanMode>>(pending_modes_)](const PassContext& pc) {
          ctx_.frames().copy_to(recording(pc).cmd, buffer(pc, destination),
                                {reinterpret_cast<const std::uint8_t*>(records->data()),
                                 records->size() * sizeof(OceanMode)});
          pending_modes_.clear();  // uploaded by the frame that records the copy
        });
  const BufferHandle planes = fft_.import_planes(g);
  BufferHandle spectra;
  g.add_pass(
      "ocean spectrum", PassKind::Compute,
      [&](PassBuilder& b) { b.read(modes, Use::ComputeStorage); spectra = b.write(planes, Use::ComputeStorage); },
      [this, push, modes, planes, n, cascade_count](const PassContext& pc) {
        const VkCommandBuffer cmd = recording(pc).cmd;
        morgana::bind(cmd, spectrum_pipeline_,
             {Descriptor::storage_buffer(buffer(pc, modes)), Descriptor::storage_buffer(buffer(pc, planes))}, &push,
             sizeof(push));
        vkCmdDispatch(cmd, groups(n * n, kGroupSize), cascade_count, 1);
      });
  const BufferHandle fields = fft_.add(g, spectra);

  // Storage-image writes are 3-4x slower than buffer writes on lavapipe (docs/lavapipe.md): the FFT writes buffers
  // and one copy moves every plane into its layer.
  const ImageHandle image = field_handle_ = g.import_image("ocean field", field_desc, {}, kept_for_views);
  ImageHandle written;
  g.add_pass(
      "ocean field image", PassKind::Transfer,
      [&](PassBuilder& b) {
        b.read(fields, Use::TransferSrc);
        written = b.write(image, Use::TransferDst);
      },
      [this, fields, image, n, plane_count, plane_bytes, slot_index, frame, generation, time_s](const PassContext& pc) {
        fields_[slot_index].frame = frame;
        fields_[slot_index].generation = generation;
        fields_[slot_index].time_s = time_s;
        std::vector<VkBufferImageCopy> copies(plane_count);
        for (std::uint32_t layer = 0; layer < plane_count; ++layer) {
          copies[layer].bufferOffset = layer * plane_bytes;
          copies[layer].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
          copies[layer].imageExtent = {n, n, 1};
        }
        vkCmdCopyBufferToImage(recording(pc).cmd, buffer(pc, fields), morgana::image(pc, image).image,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, plane_count, copies.data());
      });
  outputs.field = written;
  return outputs;
}

void OceanWaves::bind(Executor& executor) const {
  executor.bind(field_handle_, bound_field_->image.ref);
  if (reused_) return;  // the last add() added no other pass
  executor.bind(modes_handle_, modes_.buffer, modes_.size);
  fft_.bind(executor);
}

}  // namespace morgana::ocean
