#pragma once
// The 5-point Dirichlet Laplacian of a grid domain (DirectField's system: 4 psi_i - sum of the
// domain 4-neighbours = b_i) factorised as A = L L' by the multifrontal method (Duff and Reid
// 1983; Liu 1992, "The multifrontal method for sparse matrix solution") on the grid's nested
// dissection (George 1973), with every front kept between solves.
//
// The dissection is a fixed tree of rectangles: a node's own cells are the one-cell line that
// splits its rectangle (a leaf's: all its cells), its children are the two halves. A node's front
// couples its own domain cells E with the cells B outside its rectangle that elimination reaches
// (a subset of the domain cells 4-adjacent to the rectangle); it holds L_EE, L_BE = A_BE L_EE^-T
// and the update U = A_BB - L_BE L_BE' that its parent adds in (extend-add). A front therefore
// depends only on which cells are in the domain inside its rectangle and on the ring around it:
// after a change, only the nodes whose rectangle or ring holds a changed cell (a path from each
// changed leaf to the root) are factorised again, the rest is reused bit for bit. Boundary values
// enter only the right-hand side, so a change of frontier values costs a solve, no factorisation.
//
// Dense kernels: each front is an Eigen dense matrix (blocked Cholesky, triangular solves, a
// rank-k update); Eigen's block sizes are fixed (not taken from the processor's caches) so the
// bits do not depend on the machine. Exactness over the range of double: A is an M-matrix, L has
// no positive off-diagonal entries, b >= 0, so the substitutions add non-negative terms only
// (direct_field.hpp says more).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "coexplore/map/grid.hpp"
#include "coexplore/util/worker_thread.hpp"
#include "coexplore/util/zeroed_array.hpp"

namespace coex {

struct MultifrontalStats {
    int fronts = 0;             ///< nodes of the dissection with a non-empty front
    int factorised = 0;         ///< fronts factorised in this solve (the rest were kept)
    long long factor_entries = 0;  ///< entries of L below the diagonal, as dense fronts store them
    long long factorised_entries = 0;  ///< of those, in the fronts factorised in this solve
};

class MultifrontalLaplace {
public:
    MultifrontalLaplace() = default;
    explicit MultifrontalLaplace(const GridGeometry& g);

    // The per-cell arrays below (PerCell) are a std::vector or a ZeroedArray of one value per
    // grid cell (data() and size(); the size is checked).

    /// Factorises for this domain (1 = domain cell; never on the grid border), reusing every
    /// front whose rectangle and ring did not change since the last call.
    template <class PerCell>
    MultifrontalStats factorise(const PerCell& domain) {
        return factorise(domain, GridBox::all(g_));
    }
    /// The same, told that every domain cell lies in `window` (a precondition, not checked):
    /// when the window holds the last call's, only its cells are compared, copied and
    /// substituted (work that follows the explored part of a large map, not the map).
    template <class PerCell>
    MultifrontalStats factorise(const PerCell& domain, const GridBox& window) {
        require_per_cell(domain.size(), "MultifrontalLaplace: the domain mask differs from the grid");
        return factorise_cells(domain.data(), window);
    }
    /// A second thread for factorise(): the root's second subtree is factorised there (the same
    /// factor, bit for bit). Null: one thread. The worker must outlive its use and run nothing
    /// else meanwhile.
    void use_worker(WorkerThread* worker) { worker_ = worker; }
    /// Solves A x = b for the last factorised domain: b and x are per grid cell (x is 0 outside
    /// the domain). forward(b), then every front's back substitution.
    template <class PerCell>
    void solve(const PerCell& b, std::vector<double>& x) {
        forward(b);
        const double* all = solution();
        x.assign(all, all + g_.size());
    }
    /// The forward substitution L y = b for the last factorised domain (b per grid cell, read at
    /// domain cells). That of a subtree whose fronts and right-hand side did not change since
    /// the last solve is reused (the same bits). The back substitution waits for solution().
    template <class PerCell>
    void forward(const PerCell& b) {
        require_per_cell(b.size(), "MultifrontalLaplace::forward: b per grid cell");
        forward_cells(b.data());
    }
    /// x at a cell (0 outside the domain) of the last forward(): back-substitutes the fronts
    /// from the root down to the cell's own front that are not yet, each once per forward. The
    /// same operations in the same order as solve(), so the same bits; a descent that reads a
    /// few hundred cells pays for the fronts above them only.
    double solution(int cell);
    /// x per grid cell (geometry().size() values, 0 outside the domain), every front
    /// back-substituted.
    const double* solution();
    /// Fronts whose forward substitution the last forward computed (the rest were reused).
    int forward_computed() const { return forward_computed_; }
    /// Fronts back-substituted since the last forward.
    int back_computed() const { return back_computed_; }

    const GridGeometry& geometry() const { return g_; }
    /// Every cell of the grid in the dissection's elimination order (George 1973): the cells of
    /// each rectangle's two halves first, its line last, recursively; a leaf's row by row.
    std::vector<int> elimination_order() const;
    /// The cells of the rectangles that meet `window`, in the same order (the others are left
    /// out whole: the order restricted to a domain inside the window is that of all cells).
    void elimination_order(const GridBox& window, std::vector<int>& out) const;

private:
    void require_per_cell(std::size_t n, const char* what) const;
    MultifrontalStats factorise_cells(const std::uint8_t* domain, const GridBox& window);
    void forward_cells(const double* b);
    // The dissection's tree, a few ints a node (1000 x 1000 cells: 2^17 nodes), and each
    // node's factor apart, made when its rectangle first meets the window: a large map's tree
    // costs little to make, and what is never explored costs nothing more.
    struct Node {
        int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // rectangle [x0, x1) x [y0, y1)
        int child[2] = {-1, -1};
        int parent = -1;
        // Own cells: a leaf's all (row by row); otherwise the line x = line (across_x) or
        // y = line, in ascending order.
        int line = -1;
        bool across_x = false;
        bool dirty = true;
        bool forward_dirty = true;
        // The factorise() and forward() calls that last marked the node (and so its ancestors).
        unsigned marked_in = 0, forward_marked_in = 0;
        bool leaf() const { return line < 0; }
    };
    struct Front {
        // Factor, valid while the node is not dirty:
        std::vector<int> e;     // own domain cells, in order
        std::vector<int> b;     // coupled cells outside the rectangle, ascending
        Eigen::MatrixXd front;  // (|e| + |b|)^2, lower triangle: L_EE, L_BE, U
        // The last forward substitution: y_E = L_EE^-1 (...) and z = L_BE y_E, valid while the
        // node is not forward_dirty (no front and no right-hand side in the subtree changed).
        std::vector<double> y, z;
        // The positions in b grouped by the node owning the cell (an ancestor: the cells of B lie
        // on the rectangle's sides, each side on one ancestor's line), and per group its owner
        // and the end of its positions in b_by_owner. A clean node's z is subtracted only where
        // the owner's forward substitution is redone.
        std::vector<int> b_by_owner;
        std::vector<std::pair<int, int>> b_groups;
    };
    // What the forward substitution reads of a clean front before it knows whether it needs the
    // front (a small array beside fronts_, so that a walk over many clean fronts does not miss
    // the cache on each): the counts of its own domain cells and of B, and the owners of B
    // (kManyOwners in owners[0] when they do not fit).
    struct FrontHead {
        static constexpr int kManyOwners = -2;
        int ne = 0, nb = 0;
        int owners[4] = {-1, -1, -1, -1};
    };
    // visit(cell) for a node's own cells, in order.
    template <typename Visit>
    void for_each_own(const Node& n, Visit&& visit) const {
        if (n.leaf()) {
            for (int y = n.y0; y < n.y1; ++y)
                for (int x = n.x0; x < n.x1; ++x) visit(g_.index(x, y));
        } else if (n.across_x) {
            for (int y = n.y0; y < n.y1; ++y) visit(g_.index(n.line, y));
        } else {
            for (int x = n.x0; x < n.x1; ++x) visit(g_.index(x, n.line));
        }
    }
    // The same cells appended to out (one resize, then plain loops: the order is read for
    // every solve).
    void append_own(const Node& n, std::vector<int>& out) const {
        const std::size_t at = out.size();
        const int w = n.x1 - n.x0, h = n.y1 - n.y0;
        out.resize(at + static_cast<std::size_t>(n.leaf() ? w * h : n.across_x ? h : w));
        int* p = out.data() + at;
        if (n.leaf()) {
            for (int y = n.y0; y < n.y1; ++y)
                for (int k = 0, c = g_.index(n.x0, y); k < w; ++k) *p++ = c + k;
        } else if (n.across_x) {
            for (int y = n.y0; y < n.y1; ++y) *p++ = g_.index(n.line, y);
        } else {
            for (int k = 0, c = g_.index(n.x0, n.line); k < w; ++k) *p++ = c + k;
        }
    }
    static const std::vector<int>& none() {
        static const std::vector<int> empty;
        return empty;
    }
    // A node's own domain cells and coupled cells (empty before its first factor).
    const std::vector<int>& e_of(int id) const { return slot_[id] >= 0 ? fronts_[slot_[id]].e : none(); }
    const std::vector<int>& b_of(int id) const { return slot_[id] >= 0 ? fronts_[slot_[id]].b : none(); }
    int build(int x0, int x1, int y0, int y1, int parent);
    static int count_nodes(int w, int h);  // the nodes build() makes of a w x h rectangle
    void factorise_node(int id, ZeroedArray<int>& local);  // local: scratch, 0 per cell, left so
    void mark(int cell);  // the node owning this cell and its ancestors become dirty
    void mark_forward(int cell);  // the same for the forward substitution
    unsigned pass_ = 0, forward_pass_ = 0;  // the calls of factorise() and forward()
    void back_substitute(int id);  // this node's x_E, and its ancestors' first where not yet
    // visit(id) for the nodes of id's subtree whose rectangle meets the window, in the tree's
    // order (child 0, child 1, the node: the order of nodes_ with the other subtrees left out;
    // a rectangle meets the window whenever one of its children's does).
    template <typename Visit>
    void for_each_node_meeting(int id, const GridBox& window, Visit&& visit) const {
        const Node& n = nodes_[id];
        if (window.empty() || n.x1 <= window.x0 || n.x0 >= window.x1 || n.y1 <= window.y0 || n.y0 >= window.y1) return;
        for (const int c : n.child)
            if (c >= 0) for_each_node_meeting(c, window, visit);
        visit(id);
    }

    GridGeometry g_;
    std::vector<Node> nodes_;        // children before parents (post-order); the root last
    std::vector<int> slot_;          // per node: its front in fronts_, -1 before it met a window
    std::vector<Front> fronts_;      // in the order the nodes first met a window
    std::vector<FrontHead> heads_;   // per front
    // The node owning each cell, + 1: written for a node's cells when its front is made (a large
    // map's tree costs the pages of what is explored), 0 (unknown yet) elsewhere.
    ZeroedArray<int> owner_;
    int owner(int cell) const {
        const int o = owner_[static_cast<std::size_t>(cell)];
        return o > 0 ? o - 1 : find_owner(cell);
    }
    int find_owner(int cell) const;  // by a walk down the tree
    // Per grid cell, zero pages until written (util/zeroed_array.hpp): a large map costs the
    // rows of its window.
    ZeroedArray<std::uint8_t> domain_;
    ZeroedArray<int> local_;         // scratch: position + 1 of a cell in the front being assembled, 0
    ZeroedArray<int> local_worker_;  // the same for the worker's fronts
    std::vector<int> dirty_;         // scratch of factorise: the fronts to factorise, children before parents
    WorkerThread* worker_ = nullptr;
    std::vector<int> active_;        // nodes meeting region_, children before parents
    GridBox active_region_;          // the region active_ was listed for
    GridBox window_;                 // the last factorisation's window
    GridBox region_;                 // where it compared, copied and where forward() works
    ZeroedArray<double> last_b_;     // the right-hand side of the last solve
    ZeroedArray<double> x_;          // per grid cell: x where back_done_ (the rest is scratch)
    std::vector<std::uint8_t> back_done_;  // per node, since the last forward()
    std::vector<int> chain_;         // scratch of back_substitute
    std::vector<double> back_y_, back_z_;
    int forward_computed_ = 0;
    int back_computed_ = 0;
};

}  // namespace coex
