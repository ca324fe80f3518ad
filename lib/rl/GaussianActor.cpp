#include "rl/GaussianActor.hpp"

#include <cmath>
#include <numbers>

namespace dfdrl::rl {

namespace {
template <class S> S softplus(S x) {
    return std::max(x, S(0)) + std::log1p(std::exp(-std::abs(x)));
}
template <class S> S logOneMinusTanhSquared(S u) {
    return S(2) * (S(std::numbers::ln2) - u - softplus(S(-2) * u));
}
} // namespace

template <class S>
GaussianActor<S>::GaussianActor(int stateSize, int actionSize, const std::vector<int>& hiddenSizes, Rng& rng)
    : net_(stateSize, hiddenSizes, 2 * actionSize, rng) {}

template <class S>
void GaussianActor<S>::sample(const Eigen::Ref<const Matrix>& states, const Eigen::Ref<const Matrix>& noise,
                              Workspace& ws) const {
    const Matrix& out = net_.forward(states, ws.net_);
    const int m = actionSize();
    const Eigen::Index batch = states.cols();
    ws.noise_ = noise;
    ws.sigma_.resize(m, batch);
    ws.action_.resize(m, batch);
    ws.preSquash_.resize(m, batch);
    ws.logProb_.resize(batch);
    const S halfLog2Pi = S(0.5 * std::log(2.0 * std::numbers::pi));
    for (Eigen::Index j = 0; j < batch; ++j) {
        S logProb = 0;
        for (int k = 0; k < m; ++k) {
            const S logStd = std::clamp(out(m + k, j), S(logStdMin), S(logStdMax));
            const S sigma = std::exp(logStd);
            const S eps = noise(k, j);
            const S u = out(k, j) + sigma * eps;
            ws.sigma_(k, j) = sigma;
            ws.action_(k, j) = std::tanh(u);
            ws.preSquash_(k, j) = u;
            logProb += -S(0.5) * eps * eps - logStd - halfLog2Pi - logOneMinusTanhSquared(u);
        }
        ws.logProb_[j] = logProb;
    }
}

template <class S>
void GaussianActor<S>::backward(Workspace& ws, const Eigen::Ref<const Matrix>& actionGradient,
                                const Eigen::Ref<const RowVector>& logProbGradient,
                                Vector& parameterGradient) const {
    const int m = actionSize();
    const Eigen::Index batch = ws.action_.cols();
    const Matrix& out = ws.net_.output();
    ws.outputGradient_.resize(2 * m, batch);
    for (Eigen::Index j = 0; j < batch; ++j) {
        const S gP = logProbGradient[j];
        for (int k = 0; k < m; ++k) {
            const S a = ws.action_(k, j);
            const S gU = actionGradient(k, j) * (S(1) - a * a) + gP * S(2) * a;
            const S rawLogStd = out(m + k, j);
            const bool clamped = rawLogStd < S(logStdMin) || rawLogStd > S(logStdMax);
            ws.outputGradient_(k, j) = gU;
            ws.outputGradient_(m + k, j) = clamped ? S(0) : gU * ws.sigma_(k, j) * ws.noise_(k, j) - gP;
        }
    }
    net_.backward(ws.net_, ws.outputGradient_, &parameterGradient);
}

template <class S>
void GaussianActor<S>::likelihood(const Eigen::Ref<const Matrix>& states,
                                  const Eigen::Ref<const Matrix>& preSquash, Workspace& ws) const {
    const Matrix& out = net_.forward(states, ws.net_);
    const int m = actionSize();
    const Eigen::Index batch = states.cols();
    ws.noise_.resize(m, batch); // z = (u - mu) / sigma
    ws.sigma_.resize(m, batch);
    ws.logProb_.resize(batch);
    ws.entropy_.resize(batch);
    const S halfLog2Pi = S(0.5 * std::log(2.0 * std::numbers::pi));
    for (Eigen::Index j = 0; j < batch; ++j) {
        S logProb = 0, entropy = 0;
        for (int k = 0; k < m; ++k) {
            const S logStd = std::clamp(out(m + k, j), S(logStdMin), S(logStdMax));
            const S sigma = std::exp(logStd);
            const S u = preSquash(k, j);
            const S z = (u - out(k, j)) / sigma;
            ws.noise_(k, j) = z;
            ws.sigma_(k, j) = sigma;
            logProb += -S(0.5) * z * z - logStd - halfLog2Pi - logOneMinusTanhSquared(u);
            entropy += logStd + S(0.5) + halfLog2Pi;
        }
        ws.logProb_[j] = logProb;
        ws.entropy_[j] = entropy;
    }
}

template <class S>
void GaussianActor<S>::backwardLikelihood(Workspace& ws, const Eigen::Ref<const RowVector>& logProbGradient,
                                          const Eigen::Ref<const RowVector>& entropyGradient,
                                          Vector& parameterGradient) const {
    const int m = actionSize();
    const Eigen::Index batch = ws.noise_.cols();
    const Matrix& out = ws.net_.output();
    ws.outputGradient_.resize(2 * m, batch);
    for (Eigen::Index j = 0; j < batch; ++j)
        for (int k = 0; k < m; ++k) {
            const S z = ws.noise_(k, j);
            const S rawLogStd = out(m + k, j);
            const bool clamped = rawLogStd < S(logStdMin) || rawLogStd > S(logStdMax);
            ws.outputGradient_(k, j) = logProbGradient[j] * z / ws.sigma_(k, j);
            ws.outputGradient_(m + k, j) =
                clamped ? S(0) : logProbGradient[j] * (z * z - S(1)) + entropyGradient[j];
        }
    net_.backward(ws.net_, ws.outputGradient_, &parameterGradient);
}

template <class S>
typename GaussianActor<S>::Matrix
GaussianActor<S>::deterministic(const Eigen::Ref<const Matrix>& states) const {
    typename Mlp<S>::Workspace ws;
    const Matrix& out = net_.forward(states, ws);
    return out.topRows(actionSize()).array().tanh().matrix();
}

template class GaussianActor<float>;
template class GaussianActor<double>;

} // namespace dfdrl::rl
