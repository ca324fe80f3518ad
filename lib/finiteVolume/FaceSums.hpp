#pragma once
// Sums of face values into the two cells of every internal face, the basic loop of a
// finite-volume discretisation:
//     out_k[P] += v_k(f),   out_k[N] += s_k v_k(f)   (s_k = −1 for a flux, +1 for a shared value)
// Faces are visited in mesh order.  OpenFOAM orders internal faces by owner, so consecutive
// faces mostly share their owner: its sums are kept in registers for the run of faces and
// stored once, instead of a load and a store on the same address for every face (that chain of
// dependent memory operations was the largest single cost of the face loops).  Any face order
// gives the same sums.
//
//   accumulateFaceSums<1>(mesh, {div.data()}, {-1.0}, [&](Label f, Label P, Label N, double* v) {
//       v[0] = phi[f];
//   });
#include <array>
#include <vector>

#include "mesh/PolyMesh.hpp"

namespace dfdrl {

/// faceValues(f, P, N, v) sets v[0..K) for internal face f between owner P and neighbour N;
/// over the faces listed in `faces` (in increasing order, for the runs), or all if it is null.
template <int K, class FaceValues>
void accumulateFaceSums(const PolyMesh& mesh, const std::array<double*, K>& out,
                        const std::array<double, K>& neighbourSign, FaceValues&& faceValues,
                        const std::vector<Label>* faces = nullptr) {
    const Label count = faces ? static_cast<Label>(faces->size()) : mesh.nInternalFaces();
    if (count == 0)
        return;
    const Label* list = faces ? faces->data() : nullptr;
    const Label* own = mesh.owner().data();
    const Label* nei = mesh.neighbour().data();
    Label run = own[list ? list[0] : 0];
    double sum[K] = {};
    for (Label i = 0; i < count; ++i) {
        const Label f = list ? list[i] : i;
        const Label P = own[f], N = nei[f];
        if (P != run) {
            for (int k = 0; k < K; ++k) {
                out[k][run] += sum[k];
                sum[k] = 0.0;
            }
            run = P;
        }
        double v[K];
        faceValues(f, P, N, v);
        for (int k = 0; k < K; ++k) {
            sum[k] += v[k];
            out[k][N] += neighbourSign[k] * v[k];
        }
    }
    for (int k = 0; k < K; ++k)
        out[k][run] += sum[k];
}

} // namespace dfdrl
