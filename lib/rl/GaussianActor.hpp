#pragma once
// The SAC policy: a tanh-squashed Gaussian (Haarnoja et al. 2018a, "Soft Actor-Critic: Off-Policy Maximum
// Entropy Deep RL with a Stochastic Actor", appendix C).  One MLP maps a state to 2m numbers: the means mu
// (rows 0..m-1) and the log standard deviations l (rows m..2m-1, the "log sigma head"), l clamped to
// [-20, 2] as in SB3 and Tianshou.  With noise eps ~ N(0, I) (the reparameterisation trick, 2018a eq. 11;
// Haarnoja et al. 2018b, "Soft Actor-Critic Algorithms and Applications", eq. 8):
//   u = mu + sigma .* eps,   a = tanh(u),   sigma = exp(l)
//   log pi(a|s) = sum_k [ -eps_k^2 / 2 - l_k - log(2 pi) / 2 - log(1 - tanh^2 u_k) ]          (2018a, eq. 21)
// with the change-of-variables term in the stable form
//   log(1 - tanh^2 u) = 2 (log 2 - u - softplus(-2u)),
// which stays finite where tanh(u) rounds to +-1 and the naive form gives log(0).
// Derivatives (eps held fixed), for a loss L(a, log pi) with upstream gA = dL/da and gP = dL/dlog pi:
//   dL/du_k  = gA_k (1 - a_k^2) + gP 2 a_k                [d log(1 - tanh^2 u)/du = -2 tanh u]
//   dL/dmu_k = dL/du_k,   dL/dl_k = (dL/du_k sigma_k eps_k - gP) [l_k not clamped]
// The deterministic (evaluation) action is tanh(mu).
// likelihood() is the other direction, for PPO's ratio: log pi of a given pre-squash action u,
// with z = (u - mu) / sigma,
//   log pi(tanh u|s) = sum_k [ -z_k^2 / 2 - l_k - log(2 pi) / 2 - log(1 - tanh^2 u_k) ]
//   d log pi/dmu_k = z_k / sigma_k,   d log pi/dl_k = z_k^2 - 1,
// and the entropy of the Gaussian before the squashing, H = sum_k (l_k + (1 + log(2 pi)) / 2), dH/dl_k = 1
// (that of the squashed one has no closed form).
#include "rl/Mlp.hpp"

namespace dfdrl::rl {

template <class S> class GaussianActor {
public:
    using Matrix = MatrixX<S>;
    using Vector = VectorX<S>;
    using RowVector = RowVectorX<S>;
    static constexpr double logStdMin = -20.0;
    static constexpr double logStdMax = 2.0;

    /// One batch of samples and what their backward pass needs.
    class Workspace {
    public:
        const Matrix& action() const { return action_; }       // a, actionSize x batch
        const Matrix& preSquash() const { return preSquash_; } // u (a = tanh u), after sample()
        const RowVector& logProb() const { return logProb_; }  // log pi(a|s), 1 x batch
        const RowVector& entropy() const { return entropy_; }  // H before the squashing, by likelihood()
        void setWorkers(WorkerPool* workers) { net_.setWorkers(workers); }

    private:
        friend class GaussianActor;
        typename Mlp<S>::Workspace net_;
        Matrix noise_, sigma_, action_, preSquash_, outputGradient_;
        RowVector logProb_, entropy_;
    };

    GaussianActor(int stateSize, int actionSize, const std::vector<int>& hiddenSizes, Rng& rng);

    int stateSize() const { return net_.inputSize(); }
    int actionSize() const { return net_.outputSize() / 2; }
    Mlp<S>& network() { return net_; }
    const Mlp<S>& network() const { return net_; }

    /// Reparameterised samples for the columns of `states` with the given noise (actionSize x batch).
    void sample(const Eigen::Ref<const Matrix>& states, const Eigen::Ref<const Matrix>& noise,
                Workspace& ws) const;
    /// After sample(): the gradient of L wrt the network parameters, from dL/da and dL/dlog pi.
    void backward(Workspace& ws, const Eigen::Ref<const Matrix>& actionGradient,
                  const Eigen::Ref<const RowVector>& logProbGradient, Vector& parameterGradient) const;
    /// log pi and the entropy for the columns of `states` and of the pre-squash actions `preSquash`.
    void likelihood(const Eigen::Ref<const Matrix>& states, const Eigen::Ref<const Matrix>& preSquash,
                    Workspace& ws) const;
    /// After likelihood(): the gradient of L wrt the network parameters, from dL/dlog pi and dL/dH.
    void backwardLikelihood(Workspace& ws, const Eigen::Ref<const RowVector>& logProbGradient,
                            const Eigen::Ref<const RowVector>& entropyGradient,
                            Vector& parameterGradient) const;
    /// tanh(mu) for each column of `states`.
    Matrix deterministic(const Eigen::Ref<const Matrix>& states) const;

private:
    Mlp<S> net_;
};

} // namespace dfdrl::rl
