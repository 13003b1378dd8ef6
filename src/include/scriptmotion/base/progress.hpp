#pragma once
// How far long work has got (eval's sampling run, the key planners, the USD stage, info's
// summary), told to an observer the caller may give: the library counts, the caller shows it
// (scriptmotion(1) PROGRESS: the CLI's progress line; a Python callback). Without one (a null
// pointer) nothing is counted beyond a test once per block of work.

#include <cstddef>

namespace scriptmotion {

/// Told, now and then, how much of a piece of work is done.
class Progress {
public:
    virtual ~Progress() = default;
    /// `done` of `total` units are done (0 <= done <= total, total > 0; done does not decrease).
    virtual void advance(double done, double total) = 0;
};

/// progress->advance(done, total), unless progress is null.
inline void advance(Progress* progress, double done, double total) {
    if (progress) progress->advance(done, total);
}

/// Part `index` of `parts` equal parts of a larger work: its progress told to `whole` (which may
/// be null) as the whole's, in parts (index + done / total of `parts`).
class ProgressPart final : public Progress {
public:
    ProgressPart(Progress* whole, std::size_t index, std::size_t parts) : whole_(whole), index_(index), parts_(parts) {}
    void advance(double done, double total) override {
        scriptmotion::advance(whole_, double(index_) + done / total, double(parts_));
    }
    /// The part's progress, when it is to be told to the whole; null when there is no whole.
    Progress* get() { return whole_ ? this : nullptr; }

private:
    Progress* whole_;
    std::size_t index_, parts_;
};

}  // namespace scriptmotion
