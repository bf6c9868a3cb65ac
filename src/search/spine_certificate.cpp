#include "burstar/search/spine_certificate.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace burstar
{
    namespace
    {
        // True when the relation "j is distal to i" has no cycle: only then is A nilpotent and the series finite.
        bool acyclic(const JointCoupling &coupling)
        {
            const std::size_t n = coupling.joints;
            if (coupling.distal.size() != n * n)
                return false;
            // Kahn's algorithm: a joint is done once every joint distal to it is.
            std::vector<std::size_t> pending(n, 0), ready;
            for (std::size_t i = 0; i < n; ++i)
            {
                for (std::size_t j = 0; j < n; ++j)
                    pending[i] += coupling.isDistal(i, j) ? 1 : 0;
                if (pending[i] == 0)
                    ready.push_back(i);
            }
            std::size_t done = 0;
            while (!ready.empty())
            {
                const std::size_t j = ready.back();
                ready.pop_back();
                ++done;
                for (std::size_t i = 0; i < n; ++i)
                    if (coupling.isDistal(i, j) && --pending[i] == 0)
                        ready.push_back(i);
            }
            return done == n;
        }
    }  // namespace

    SpineCertificate::SpineCertificate(const JointCoupling &coupling)
      : n_(coupling.joints)
      , usable_(acyclic(coupling))
      , distal_(coupling.distal)
      , a_(n_)
      , v_(n_)
      , next_(n_)
      , coefficients_(n_ + 2)
      , whole_(n_ + 2)
      , perJoint_(n_ * (n_ + 2))
      , level_(n_)
      , order_(n_)
    {
        // A chain (every revolute joint has all joints beyond it distal, a translation none) lets A v be taken as
        // suffix sums: O(n) per power instead of O(n^2).
        chain_ = usable_;
        rowUsed_.assign(n_, 0);
        for (std::size_t i = 0; i < n_ && chain_; ++i)
        {
            bool any = false, all = true;
            for (std::size_t j = 0; j < n_; ++j)
            {
                const bool distal = coupling.isDistal(i, j);
                any = any || distal;
                all = all && (distal == (j > i));
            }
            rowUsed_[i] = any ? 1 : 0;
            chain_ = !any || all;
        }
    }

    std::size_t SpineCertificate::polynomial(const double *radii, std::size_t stride, std::vector<double> &c,
                                             std::vector<double> *perJoint)
    {
        // Only c[1 .. degree] (and perJoint's entries up to the degree) are written: nothing reads beyond.
        const std::size_t width = n_ + 2;
        const double *a = a_.data();
        double *v = v_.data(), *next = next_.data();
        double *out = c.data();
        double *joint = perJoint ? perJoint->data() : nullptr;
        out[0] = 0.0;
        for (std::size_t i = 0; i < n_; ++i)
            v[i] = radii[i * stride];
        // v = A^m R; term m of the displacement bound is t^(m+1) / (m+1)! * a . v.
        double inverseFactorial = 1.0;
        std::size_t degree = 0;
        for (std::size_t m = 0; m <= n_; ++m)
        {
            inverseFactorial /= double(m + 1);
            double dot = 0.0;
            for (std::size_t i = 0; i < n_; ++i)
                dot += a[i] * v[i];
            out[m + 1] = dot * inverseFactorial;
            if (joint)
                for (std::size_t j = 0; j < n_; ++j)
                    joint[j * width + m + 1] = v[j] * inverseFactorial;
            degree = m + 1;
            bool zero = true;
            if (chain_)
            {
                double suffix = 0.0;  // sum of a_j v_j over the joints beyond i
                for (std::size_t i = n_; i-- > 0;)
                {
                    next[i] = rowUsed_[i] ? suffix : 0.0;
                    zero = zero && next[i] == 0.0;
                    suffix += a[i] * v[i];
                }
            }
            else
                for (std::size_t i = 0; i < n_; ++i)
                {
                    double sum = 0.0;
                    const char *row = &distal_[i * n_];
                    for (std::size_t j = 0; j < n_; ++j)
                        if (row[j])
                            sum += a[j] * v[j];
                    next[i] = sum;
                    zero = zero && sum == 0.0;
                }
            if (zero)
                break;
            std::swap(v, next);
        }
        return degree;
    }

    double SpineCertificate::evaluate(const std::vector<double> &c, std::size_t degree, double t)
    {
        double p = 0.0;
        for (std::size_t k = degree; k >= 1; --k)
            p = (p + c[k]) * t;
        return p;
    }

    double SpineCertificate::below(const std::vector<double> &c, std::size_t degree, double level, double limit)
    {
        if (!(level > 0.0) || !(limit > 0.0))
            return 0.0;
        if (evaluate(c, degree, limit) < level)
            return limit;
        // p is increasing and convex on t >= 0 (non-negative coefficients): Newton's steps from above stay above
        // the root and approach it monotonically. p(t) >= c1 t puts the root below level / c1, where the
        // first-order term, usually the largest, leaves only a few steps to go.
        double t = c[1] > 0.0 ? std::min(limit, level / c[1]) : limit;
        if (evaluate(c, degree, t) < level)
            return t;
        for (int iteration = 0; iteration < 100; ++iteration)
        {
            const double excess = evaluate(c, degree, t) - level;
            if (excess <= 1e-14 * level)
                break;
            double slope = 0.0;
            for (std::size_t k = degree; k >= 1; --k)
                slope = slope * t + double(k) * c[k];
            if (!(slope > 0.0) || !std::isfinite(slope))
                return 0.0;
            const double next = t - excess / slope;
            if (!(next < t))
                break;
            t = std::max(next, 0.0);
        }
        // Then just below it: the motion must stop short of the distance it certifies.
        double step = std::max(1e-12 * t, 1e-300);
        for (int k = 0; k < 64 && t > 0.0; ++k, step *= 2.0)
        {
            if (evaluate(c, degree, t) < level)
                return t;
            t = std::max(t - step, 0.0);
        }
        return 0.0;
    }

    double SpineCertificate::displacementBound(const ClearanceReport &report, const double *delta, double t)
    {
        for (std::size_t j = 0; j < n_; ++j)
            a_[j] = std::abs(delta[j]);
        const std::size_t degree = polynomial(report.jointRadii.data(), 1, coefficients_, nullptr);
        return evaluate(coefficients_, degree, t);
    }

    double SpineCertificate::reach(const ClearanceReport &report, const double *delta, double slack)
    {
        if (!usable_ || report.stoppedEarly || report.jointRadii.size() != n_ || !(report.clearance - slack > 0.0))
            return 0.0;
        for (std::size_t j = 0; j < n_; ++j)
        {
            a_[j] = std::abs(delta[j]);
            if (!std::isfinite(a_[j]) || !std::isfinite(report.jointRadii[j]))
                return 0.0;
        }
        double t = 1.0;
        const bool self = report.selfClearance.size() == n_;
        const std::size_t width = n_ + 2;
        const std::size_t degree = polynomial(report.jointRadii.data(), 1, whole_, self ? &perJoint_ : nullptr);

        // The world: per link where the report has the profile (each link's distance against its own radii,
        // never worse than the whole robot's nearest distance against the largest radii), else the whole robot.
        const std::size_t links = report.linkCount();
        if (links > 0 && report.linkRadii.size() == n_ * links)
        {
            // Link k's bound is its first-order term plus higher terms no larger than the whole robot's (its radii
            // are no larger), so c1_k t + H(t) < d_k says link k cannot limit the motion at t, nor at any smaller
            // t; and d_k / c1_k is above its root. Starting at the smallest of those, most links are settled
            // without their own polynomial.
            linkFirst_.resize(links);
            for (std::size_t k = 0; k < links; ++k)
            {
                double first = 0.0;
                for (std::size_t i = 0; i < n_; ++i)
                    first += a_[i] * report.linkRadii[i * links + k];
                linkFirst_[k] = first;
                if (first > 0.0)
                    t = std::min(t, (report.linkDistance[k] - slack) / first);
            }
            t = std::max(t, 0.0);
            for (std::size_t k = 0; k < links && t > 0.0; ++k)
            {
                const double distance = report.linkDistance[k] - slack;
                const double higher = evaluate(whole_, degree, t) - whole_[1] * t;
                if (linkFirst_[k] * t + higher < distance)
                    continue;
                const std::size_t linkDegree = polynomial(&report.linkRadii[k], links, coefficients_, nullptr);
                t = below(coefficients_, linkDegree, distance, t);
            }
        }
        else
            t = below(whole_, degree, report.clearance - slack, t);
        if (t <= 0.0 || !self)
            return t;

        // Self-collision: a checked pair of links is moved apart or together only by the joints that change
        // their relative position, each of which has its self clearance at most the pair's distance. So it is
        // enough that, for every level L among the self clearances, the joints whose self clearance is <= L move
        // points by less than L in all.
        std::iota(order_.begin(), order_.end(), std::size_t(0));
        std::sort(order_.begin(), order_.end(),
                  [&](std::size_t x, std::size_t y) { return report.selfClearance[x] < report.selfClearance[y]; });
        std::fill(coefficients_.begin(), coefficients_.begin() + std::ptrdiff_t(degree) + 1, 0.0);
        bool moving = false;
        for (std::size_t rank = 0; rank < n_ && t > 0.0; ++rank)
        {
            const std::size_t j = order_[rank];
            const double level = report.selfClearance[j];
            if (!(level < std::numeric_limits<double>::infinity()))
                break;
            for (std::size_t k = 1; k <= degree; ++k)
                coefficients_[k] += a_[j] * perJoint_[j * width + k];
            moving = moving || a_[j] > 0.0;
            // Joints of equal self clearance form one level.
            if (rank + 1 < n_ && report.selfClearance[order_[rank + 1]] == level)
                continue;
            if (moving)
                t = below(coefficients_, degree, level - slack, t);
        }
        return t;
    }
}  // namespace burstar
