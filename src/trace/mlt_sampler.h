#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/rng.h"

namespace glint {

// The primary sample space of Kelemen et al. (2002): a path is a function of the uniform numbers
// it draws, and Metropolis mutations move those numbers — a large step draws them all afresh, a
// small step perturbs each by a normal offset of deviation `sigma`, wrapped into [0, 1). Both
// proposals are symmetric, so the acceptance probability is the ratio of the contributions.
//
// Numbers are mutated lazily, when the path asks for them (as in pbrt-v3's MLTSampler): a number
// the last few proposals did not reach gets all the small steps it missed at once (their sum is
// one normal step of deviation sigma·√n), or a fresh value if a large step was accepted since
// it was last drawn. So a path may use any number of dimensions, and a rejected proposal costs
// the restoring of just the numbers it changed.
class MltSampler {
  public:
    // A chain in the state `start` (the numbers a bootstrap path drew), as after an accepted
    // large step: numbers beyond those are drawn afresh when a path first asks for them.
    MltSampler(const std::vector<float>& start, Rng rng, float sigma, float large_step_probability)
        : rng_(rng), sigma_(sigma), large_step_probability_(large_step_probability) {
        for (float v : start) numbers_.push_back(Number{v, v, 1, 1});
        iteration_ = last_large_step_ = 1;
    }

    // Starts a proposal: a large step with the configured probability, else a small step.
    void start_iteration() {
        ++iteration_;
        large_step_ = rng_.next_float() < large_step_probability_;
        next_ = 0;
    }

    float next_1d() { return mutate(next_++); }
    Vec2 next_2d() {
        float x = next_1d();
        return Vec2(x, next_1d());
    }

    void accept() {
        if (large_step_) last_large_step_ = iteration_;
    }
    void reject() {
        for (Number& n : numbers_)
            if (n.modified == iteration_) {
                n.value = n.backup;
                n.modified = n.backup_modified;
            }
        --iteration_;
    }

  private:
    struct Number {
        float value = 0.0f, backup = 0.0f;
        int64_t modified = 0, backup_modified = 0;  // the iteration that last set the value
    };

    float mutate(size_t index) {
        if (index >= numbers_.size()) numbers_.resize(index + 1);
        Number& n = numbers_[index];
        if (n.modified < last_large_step_) {  // the accepted large step would have redrawn it
            n.value = rng_.next_float();
            n.modified = last_large_step_;
        }
        n.backup = n.value;
        n.backup_modified = n.modified;
        if (large_step_) {
            n.value = rng_.next_float();
        } else {
            float deviation = sigma_ * std::sqrt(float(iteration_ - n.modified));
            n.value = wrap(n.value + deviation * standard_normal());
        }
        n.modified = iteration_;
        return n.value;
    }

    // Box–Muller; one of the pair is enough.
    float standard_normal() {
        float u1 = 1.0f - rng_.next_float();  // (0, 1]: the logarithm stays finite
        float u2 = rng_.next_float();
        return std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * kPi * u2);
    }

    static float wrap(float v) {
        v -= std::floor(v);
        return v < 1.0f ? v : std::nextafter(1.0f, 0.0f);  // −tiny − floor rounds to 1
    }

    Rng rng_;
    float sigma_, large_step_probability_;
    std::vector<Number> numbers_;
    int64_t iteration_ = 0, last_large_step_ = 0;
    bool large_step_ = false;
    size_t next_ = 0;
};

// Passes on a stream's numbers and keeps them: the primary sample vector of a bootstrap path,
// from which a Metropolis chain can start.
template <typename Stream>
class RecordedSamples {
  public:
    explicit RecordedSamples(Stream& stream) : stream_(stream) {}
    float next_1d() { return values.emplace_back(stream_.next_1d()); }
    Vec2 next_2d() {
        Vec2 u = stream_.next_2d();
        values.push_back(u.x);
        values.push_back(u.y);
        return u;
    }
    std::vector<float> values;

  private:
    Stream& stream_;
};

}  // namespace glint
