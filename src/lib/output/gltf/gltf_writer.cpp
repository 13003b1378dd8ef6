// glTF 2.0 and GLB output (scriptmotion(1) "glTF options"). The asset is assembled once, after
// the last key: accessors need their min and max, and CUBICSPLINE keys need the next key's time.

#include "output/gltf/gltf_buffer.hpp"
#include "output/gltf/gltf_container.hpp"
#include "output/gltf/gltf_document.hpp"
#include "output/gltf/key_planner.hpp"
#include "output/gltf/viewer_curve.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>

#include <cmath>
#include <ostream>
#include <stdexcept>

namespace scriptmotion {
namespace {

// A sample sink: it keeps the samples' times, in float32, and plans their keys in finish().
class GltfWriterImpl final : public GltfWriter {
public:
    GltfWriterImpl(std::ostream& out, const Motion& motion, const GltfOptions& options, const DocumentInfo& info)
        : out_(out), motion_(motion), options_(options), info_(info) {}

    void write(const State& state, std::size_t) override { gltf::append_key_time(times_, report_.time_offset, state.time); }
    void flush() override { out_.flush(); }
    void finish() override {
        const GltfKeys keys = gltf::keys_at(motion_, times_, report_.time_offset, options_.interpolation);
        write_gltf(out_, motion_, keys, options_, info_);
        report_ = keys.report;
    }
    const GltfReport& report() const override { return report_; }

private:
    std::ostream& out_;
    const Motion& motion_;
    GltfOptions options_;
    DocumentInfo info_;
    std::vector<double> times_;  // float32 key times (motion time less time_offset)
    GltfReport report_;
};

}  // namespace

void write_gltf(std::ostream& out, const Motion& motion, const GltfKeys& keys, const GltfOptions& options,
                const DocumentInfo& info) {
    if (keys.keys.size() < 2) throw ArgumentError({"glTF animation needs at least two sample times"});
    gltf::Buffer buffer;
    nlohmann::ordered_json doc = gltf::gltf_document(motion, keys, options, info, buffer);
    if (options.binary) {
        gltf::write_glb(out, std::move(doc), buffer.bytes());
    } else {
        gltf::write_gltf_text(out, std::move(doc), buffer.bytes());
    }
    out.flush();
}

std::unique_ptr<GltfWriter> make_gltf_writer(std::ostream& out, const Motion& motion, const GltfOptions& options,
                                             const DocumentInfo& info) {
    return std::make_unique<GltfWriterImpl>(out, motion, options, info);
}

}  // namespace scriptmotion
