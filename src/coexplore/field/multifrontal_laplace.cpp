#include "coexplore/field/multifrontal_laplace.hpp"

#include <algorithm>

#include "coexplore/util/error.hpp"

namespace coex {

namespace {
// Rectangles of at most this many cells are leaves.
constexpr int kLeafCells = 16;
}  // namespace

MultifrontalLaplace::MultifrontalLaplace(const GridGeometry& g)
    : g_(g), owner_(static_cast<std::size_t>(g.size())), local_(static_cast<std::size_t>(g.size())) {
    // Eigen chooses the block sizes of its dense kernels from the processor's cache sizes unless
    // they are set; fixed sizes keep the order of the sums, hence the bits, the same everywhere.
    Eigen::setCpuCacheSizes(32 * 1024, 256 * 1024, 2 * 1024 * 1024);
    if (g.size() <= 0) return;
    nodes_.reserve(static_cast<std::size_t>(count_nodes(g.width, g.height)));  // no moves while it grows (1000 x 1000: 2^17 nodes)
    build(0, g.width, 0, g.height, -1);
    slot_.assign(nodes_.size(), -1);
}

int MultifrontalLaplace::count_nodes(int w, int h) {
    // The tree build() makes of a w x h rectangle, counted without making it.
    if (w * h <= kLeafCells || (w < 3 && h < 3)) return 1;
    const int side = w >= h ? w : h, other = w >= h ? h : w, half = side / 2;
    auto count = [&](int s) { return w >= h ? count_nodes(s, other) : count_nodes(other, s); };
    return 1 + count(half) + (half + 1 < side ? count(side - half - 1) : 0);
}

int MultifrontalLaplace::build(int x0, int x1, int y0, int y1, int parent) {
    Node node;
    node.x0 = x0, node.x1 = x1, node.y0 = y0, node.y1 = y1;
    node.parent = parent;
    const int w = x1 - x0, h = y1 - y0;
    int children[2] = {-1, -1};
    if (w * h <= kLeafCells || (w < 3 && h < 3)) {
        // a leaf: all its cells
    } else if (w >= h) {  // a line across the longer side, the halves beside it
        const int xm = x0 + w / 2;
        children[0] = build(x0, xm, y0, y1, -1);
        children[1] = xm + 1 < x1 ? build(xm + 1, x1, y0, y1, -1) : -1;
        node.line = xm;
        node.across_x = true;
    } else {
        const int ym = y0 + h / 2;
        children[0] = build(x0, x1, y0, ym, -1);
        children[1] = ym + 1 < y1 ? build(x0, x1, ym + 1, y1, -1) : -1;
        node.line = ym;
    }
    const int id = static_cast<int>(nodes_.size());
    node.child[0] = children[0], node.child[1] = children[1];
    nodes_.push_back(std::move(node));
    for (const int c : children)
        if (c >= 0) nodes_[c].parent = id;
    return id;
}

std::vector<int> MultifrontalLaplace::elimination_order() const {
    std::vector<int> out;
    out.reserve(static_cast<std::size_t>(g_.size()));
    for (const Node& n : nodes_) append_own(n, out);  // children before parents
    return out;
}

void MultifrontalLaplace::elimination_order(const GridBox& window, std::vector<int>& out) const {
    out.clear();
    if (nodes_.empty()) return;
    for_each_node_meeting(static_cast<int>(nodes_.size()) - 1, window, [&](int id) { append_own(nodes_[id], out); });
}

int MultifrontalLaplace::find_owner(int cell) const {
    // Down from the root: the half holding the cell until a node's line or a leaf holds it.
    const Cell c = g_.cell_of_index(cell);
    int id = static_cast<int>(nodes_.size()) - 1;
    for (;;) {
        const Node& n = nodes_[static_cast<std::size_t>(id)];
        if (n.leaf()) return id;
        const int at = n.across_x ? c.x : c.y;
        if (at == n.line) return id;
        id = n.child[at < n.line ? 0 : 1];
    }
}

void MultifrontalLaplace::mark(int cell) {
    // The walk up stops at a node marked in this call, whose ancestors are then marked too; not
    // at one that is merely dirty: a node outside the region is not walked, so it stays dirty
    // (from the first call, or marked as a neighbour of a changed cell) below clean ancestors.
    for (int n = owner(cell); n >= 0 && nodes_[n].marked_in != pass_; n = nodes_[n].parent) {
        nodes_[n].dirty = true;
        nodes_[n].marked_in = pass_;
    }
}

void MultifrontalLaplace::mark_forward(int cell) {
    for (int n = owner(cell); n >= 0 && nodes_[n].forward_marked_in != forward_pass_; n = nodes_[n].parent) {
        nodes_[n].forward_dirty = true;
        nodes_[n].forward_marked_in = forward_pass_;
    }
}

void MultifrontalLaplace::require_per_cell(std::size_t n, const char* what) const {
    require(n == static_cast<std::size_t>(g_.size()), what);
}

MultifrontalStats MultifrontalLaplace::factorise_cells(const std::uint8_t* domain, const GridBox& window) {
    const std::size_t cells = static_cast<std::size_t>(g_.size());
    back_done_.clear();  // solution() needs a forward() on the new factor
    ++pass_;
    const int w = g_.width, h = g_.height;
    // The 5-point stencil reads all four neighbours of a domain cell without bounds checks.
    auto on_border = [&](int x, int y) {
        require(!domain[g_.index(x, y)], "MultifrontalLaplace: a domain cell lies on the grid border");
    };
    for (int x = 0; x < w; ++x) on_border(x, 0), on_border(x, h - 1);
    for (int y = 0; y < h; ++y) on_border(0, y), on_border(w - 1, y);
    // Outside the last window and this one the domain is empty in both, so the comparison and
    // the copy can stop at this window when it holds the last.
    // The first call too: every node is dirty and has no front yet, and no domain cell lies
    // outside the window, so the nodes that miss it stay empty.
    const bool fresh = domain_.size() != cells;
    region_ = fresh || window.contains(window_) ? window : GridBox::all(g_);
    window_ = window;
    // The fronts to walk: those whose rectangle meets the region, in the tree's order. The
    // others hold no domain cell now or since they were last walked (their fronts are empty),
    // and a rectangle meets the region whenever one of its children's does.
    if (active_.empty() || !(region_ == active_region_)) {  // the list of the same region is the same
        active_.clear();
        if (!nodes_.empty()) for_each_node_meeting(static_cast<int>(nodes_.size()) - 1, region_, [&](int id) { active_.push_back(id); });
        active_region_ = region_;
        for (const int id : active_)  // here, not on the worker: fronts_ may grow
            if (slot_[id] < 0) {
                slot_[id] = static_cast<int>(fronts_.size());
                fronts_.emplace_back();
                heads_.emplace_back();
                for_each_own(nodes_[id], [&](int c) { owner_[c] = id + 1; });
            }
    }
    if (fresh) {
        for (Node& n : nodes_) n.dirty = true;
        domain_ = ZeroedArray<std::uint8_t>(cells);  // the domain lies in the window
        copy_box(g_, window, domain, domain_.data());
    } else {
        // A changed cell changes the fronts whose rectangle holds it (its owner and the owner's
        // ancestors) and those whose ring holds it (ancestors of its neighbours' owners).
        for (int y = region_.y0; y < region_.y1; ++y)
            for (int x = region_.x0, c = g_.index(region_.x0, y); x < region_.x1; ++x, ++c) {
                if (domain[c] == domain_[c]) continue;
                mark(c);
                if (x > 0) mark(c - 1);
                if (x + 1 < w) mark(c + 1);
                if (y > 0) mark(c - w);
                if (y + 1 < h) mark(c + w);
                domain_[c] = domain[c];
                if (!domain[c] && x_.size() == cells) x_[c] = 0.0;  // forward() leaves x_ 0 outside the domain
            }
    }
    // Entries of L below the diagonal in a front: L_EE's strict lower triangle and L_BE.
    auto entries = [&](int id) {
        const FrontHead& f = heads_[static_cast<std::size_t>(slot_[id])];
        const long long e = f.ne, b = f.nb;
        return e * (e > 0 ? e - 1 : 0) / 2 + e * b;
    };
    // The dirty fronts, children before parents. Those of the root's two subtrees depend on
    // nothing of the other's (a front reads its children's only), so with a worker the second
    // subtree's are factorised there while this thread does the first's (each with its own
    // scratch), then the root: the same operations on the same data, the same bits.
    dirty_.clear();
    for (const int id : active_)
        if (nodes_[id].dirty) dirty_.push_back(id);
    const auto factorise_range = [&](std::size_t from, std::size_t to, ZeroedArray<int>& local) {
        for (std::size_t k = from; k < to; ++k) {
            factorise_node(dirty_[k], local);
            nodes_[dirty_[k]].forward_dirty = true;
        }
    };
    const int root = static_cast<int>(nodes_.size()) - 1;
    std::size_t split = dirty_.size();  // dirty_[0, split): this thread; [split, size - 1): the worker
    if (worker_ && dirty_.size() > 2 && dirty_.back() == root && nodes_[root].child[0] >= 0) {
        // Nodes are stored in post-order: the first child's subtree holds the ids up to its own.
        const int first_subtree_end = nodes_[root].child[0];
        split = static_cast<std::size_t>(std::partition_point(dirty_.begin(), dirty_.end() - 1, [&](int id) { return id <= first_subtree_end; }) -
                                         dirty_.begin());
    }
    if (split + 1 < dirty_.size()) {
        local_worker_.ensure_size(local_.size());
        run_both(
            worker_, [&] { factorise_range(split, dirty_.size() - 1, local_worker_); }, [&] { factorise_range(0, split, local_); });
        factorise_range(dirty_.size() - 1, dirty_.size(), local_);
    } else {
        factorise_range(0, dirty_.size(), local_);
    }
    MultifrontalStats stats;
    stats.factorised = static_cast<int>(dirty_.size());
    for (const int id : dirty_) stats.factorised_entries += entries(id);
    for (const int id : active_) {
        const FrontHead& f = heads_[static_cast<std::size_t>(slot_[id])];
        if (f.ne > 0 || f.nb > 0) ++stats.fronts;
        stats.factor_entries += entries(id);
    }
    return stats;
}

void MultifrontalLaplace::factorise_node(int id, ZeroedArray<int>& local) {
    const int w = g_.width;
    Node& rect = nodes_[id];
    rect.dirty = false;
    Front& node = fronts_[slot_[id]];
    node.e.clear();
    for_each_own(rect, [&](int c) {
        if (domain_[c]) node.e.push_back(c);
    });
    // B: the children's coupled cells outside this rectangle, and the domain neighbours of E
    // outside it (cells inside it are this node's own line or eliminated below).
    auto outside = [&](int c) {
        const Cell p = g_.cell_of_index(c);
        return p.x < rect.x0 || p.x >= rect.x1 || p.y < rect.y0 || p.y >= rect.y1;
    };
    node.b.clear();
    for (const int ch : rect.child)
        if (ch >= 0)
            for (const int c : b_of(ch))
                if (outside(c)) node.b.push_back(c);
    for (const int c : node.e)
        for (const int j : {c - w, c - 1, c + 1, c + w})
            if (domain_[j] && outside(j)) node.b.push_back(j);
    std::sort(node.b.begin(), node.b.end());
    node.b.erase(std::unique(node.b.begin(), node.b.end()), node.b.end());
    // B's positions grouped by owner: a counting sort over the few owners, in order of appearance
    // (counts, then starts, then each position placed; a group's entry ends at its end).
    node.b_groups.clear();
    auto group_of = [&](int o) {
        return std::find_if(node.b_groups.begin(), node.b_groups.end(), [&](const std::pair<int, int>& q) { return q.first == o; });
    };
    for (const int c : node.b) {
        const int o = owner(c);
        const auto q = group_of(o);
        if (q == node.b_groups.end()) node.b_groups.emplace_back(o, 1);
        else ++q->second;
    }
    for (int at = 0; auto& q : node.b_groups) {
        const int count = q.second;
        q.second = at;
        at += count;
    }
    node.b_by_owner.resize(node.b.size());
    for (std::size_t k = 0; k < node.b.size(); ++k) node.b_by_owner[static_cast<std::size_t>(group_of(owner(node.b[k]))->second++)] = static_cast<int>(k);
    FrontHead& head = heads_[static_cast<std::size_t>(slot_[id])];
    head = FrontHead{};
    head.ne = static_cast<int>(node.e.size());
    head.nb = static_cast<int>(node.b.size());
    if (node.b_groups.size() > 4) head.owners[0] = FrontHead::kManyOwners;
    else
        for (std::size_t q = 0; q < node.b_groups.size(); ++q) head.owners[q] = node.b_groups[q].first;

    const int ne = static_cast<int>(node.e.size()), nb = static_cast<int>(node.b.size()), nf = ne + nb;
    node.front.setZero(nf, nf);
    if (nf == 0) return;
    for (int k = 0; k < ne; ++k) local[node.e[k]] = k + 1;  // position + 1; 0: not in this front
    for (int k = 0; k < nb; ++k) local[node.b[k]] = ne + k + 1;
    // This node's columns of A (the lower triangle): 4 on the diagonal, -1 to each domain
    // neighbour that comes later in the order (own cells after this one, cells of B).
    Eigen::MatrixXd& f = node.front;
    for (int k = 0; k < ne; ++k) {
        const int c = node.e[k];
        f(k, k) += 4.0;
        for (const int j : {c - w, c - 1, c + 1, c + w}) {
            const int lj = domain_[j] ? local[j] - 1 : -1;
            if (lj > k) f(lj, k) -= 1.0;
        }
    }
    // Extend-add the children's updates (their B lies in this node's E and B), each entry of a
    // child's B looked up once (a thread's scratch: the worker factorises fronts too).
    thread_local std::vector<int> at;
    for (const int ch : rect.child) {
        if (ch < 0 || slot_[ch] < 0) continue;  // a child that never met a window is empty
        const Front& child = fronts_[slot_[ch]];
        const int cne = static_cast<int>(child.e.size()), cnb = static_cast<int>(child.b.size());
        at.resize(static_cast<std::size_t>(cnb));
        for (int p = 0; p < cnb; ++p) at[static_cast<std::size_t>(p)] = local[child.b[p]] - 1;
        for (int q = 0; q < cnb; ++q) {
            const int lq = at[static_cast<std::size_t>(q)];
            const double* column = child.front.data() + static_cast<Eigen::Index>(cne + q) * child.front.rows() + cne;
            for (int p = q; p < cnb; ++p) {
                const int lp = at[static_cast<std::size_t>(p)];
                f(std::max(lp, lq), std::min(lp, lq)) += column[p];
            }
        }
    }
    for (const int c : node.e) local[c] = 0;
    for (const int c : node.b) local[c] = 0;
    if (ne == 0) return;  // no own cells: the children's updates pass through
    Eigen::Ref<Eigen::MatrixXd> ee = f.topLeftCorner(ne, ne);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(ee);
    require(llt.info() == Eigen::Success, "MultifrontalLaplace: a front is not positive definite (the Laplacian should be)");
    if (nb == 0) return;
    // L_BE = A_BE L_EE^-T, then U = A_BB - L_BE L_BE'.
    f.topLeftCorner(ne, ne).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(f.bottomLeftCorner(nb, ne));
    f.bottomRightCorner(nb, nb).selfadjointView<Eigen::Lower>().rankUpdate(f.bottomLeftCorner(nb, ne), -1.0);
}

namespace {

// The substitutions on one front (column-major, leading dimension ld), written as plain column
// loops: most fronts are a few cells, where the call overhead of the general kernels dominates.
// y <- L^-1 y for the lower triangle L of the leading n x n block.
void lower_solve(const double* f, Eigen::Index ld, int n, double* y) {
    for (int j = 0; j < n; ++j) {
        const double* col = f + j * ld;
        const double yj = y[j] / col[j];
        y[j] = yj;
        for (int i = j + 1; i < n; ++i) y[i] -= col[i] * yj;
    }
}

// The dot product of two arrays by Eigen's vectorised reduction (a plain loop is one dependent
// add per element: the compiler may not reassociate it).
double dot(const double* a, const double* b, int n) {
    if (n <= 0) return 0.0;
    return Eigen::Map<const Eigen::VectorXd>(a, n).dot(Eigen::Map<const Eigen::VectorXd>(b, n));
}

// y <- L^-T y.
void lower_transpose_solve(const double* f, Eigen::Index ld, int n, double* y) {
    for (int j = n - 1; j >= 0; --j) {
        const double* col = f + j * ld;
        y[j] = (y[j] - dot(col + j + 1, y + j + 1, n - j - 1)) / col[j];
    }
}

}  // namespace

void MultifrontalLaplace::forward_cells(const double* b) {
    require(!domain_.empty(), "MultifrontalLaplace::forward: factorise first");
    const std::size_t cells = static_cast<std::size_t>(g_.size());
    // x_ is 0 outside the domain; the domain, this one and every earlier one since the region
    // was last the whole grid, lies in the region.
    const bool compare = last_b_.size() == cells && x_.size() == cells;
    ++forward_pass_;
    if (!compare) {
        x_ = ZeroedArray<double>(cells);
        last_b_ = ZeroedArray<double>(cells);
    }
    // The changed values mark their fronts; only the fronts to redo start from b (x_ is 0
    // outside the domain: factorise clears a cell that leaves it).
    for (int y = region_.y0; y < region_.y1; ++y)
        for (int c = g_.index(region_.x0, y), end = c + (region_.x1 - region_.x0); c < end; ++c)
            if (domain_[c] && (!compare || b[c] != last_b_[c])) {
                mark_forward(c);
                last_b_[c] = b[c];
            }
    for (const int id : active_)
        if (nodes_[id].forward_dirty && slot_[id] >= 0)
            for (const int c : fronts_[static_cast<std::size_t>(slot_[id])].e) x_[c] = b[c];
    forward_computed_ = 0;
    back_computed_ = 0;
    back_done_.assign(nodes_.size(), 0);
    // Forward: y_E = L_EE^-1 (b_E - contributions of the eliminated cells), passed on to B.
    for (const int id : active_) {
        Node& tree_node = nodes_[id];
        const int slot = slot_[id];
        const FrontHead* head = slot >= 0 ? &heads_[static_cast<std::size_t>(slot)] : nullptr;
        const int ne = head ? head->ne : 0;
        if (ne == 0) {  // nothing to substitute; clean, so that marks pass on to its ancestors
            tree_node.forward_dirty = false;
            continue;
        }
        if (!tree_node.forward_dirty && head->owners[0] != FrontHead::kManyOwners) {
            bool needed = false;  // by an owner of B whose forward substitution is redone
            for (const int o : head->owners) needed = needed || (o >= 0 && nodes_[static_cast<std::size_t>(o)].forward_dirty);
            if (!needed) continue;
        }
        Front& n = fronts_[slot];
        const int nb = static_cast<int>(n.b.size());
        if (!tree_node.forward_dirty) {
            // The subtree is as it was: so are y_E (back_substitute reads it from the front) and
            // z. z is subtracted only from the cells of owners whose forward substitution is
            // redone (forward-dirty; they come later in the order): elsewhere x_ is not read
            // before the back substitution writes it. At each such cell the same subtractions
            // in the same order as over every cell: the same bits.
            for (int from = 0; const auto& [owner, end] : n.b_groups) {
                if (nodes_[static_cast<std::size_t>(owner)].forward_dirty)
                    for (int q = from; q < end; ++q) {
                        const int k = n.b_by_owner[static_cast<std::size_t>(q)];
                        x_[n.b[k]] -= n.z[k];
                    }
                from = end;
            }
            continue;
        }
        ++forward_computed_;
        const double* f = n.front.data();
        const Eigen::Index ld = n.front.rows();
        n.y.resize(static_cast<std::size_t>(ne));
        for (int k = 0; k < ne; ++k) n.y[k] = x_[n.e[k]];
        lower_solve(f, ld, ne, n.y.data());
        n.z.assign(static_cast<std::size_t>(nb), 0.0);
        for (int j = 0; j < ne; ++j) {  // z = L_BE y
            const double* col = f + j * ld + ne;
            const double yj = n.y[j];
            for (int i = 0; i < nb; ++i) n.z[i] += col[i] * yj;
        }
        for (int k = 0; k < nb; ++k) x_[n.b[k]] -= n.z[k];
        tree_node.forward_dirty = false;
    }
}

void MultifrontalLaplace::back_substitute(int id) {
    // x_E = L_EE^-T (y_E - L_BE' x_B). B lies in the ancestors' own cells, so their x comes
    // first: the chain of nodes not yet back-substituted above this one, the topmost first (a
    // node done implies its ancestors are).
    chain_.clear();
    for (int n = id; n >= 0 && !back_done_[n]; n = nodes_[n].parent) chain_.push_back(n);
    for (auto it = chain_.rbegin(); it != chain_.rend(); ++it) {
        back_done_[*it] = 1;
        if (e_of(*it).empty()) continue;
        const Front& n = fronts_[slot_[*it]];
        const int ne = static_cast<int>(n.e.size()), nb = static_cast<int>(n.b.size());
        ++back_computed_;
        const double* f = n.front.data();
        const Eigen::Index ld = n.front.rows();
        back_y_.resize(static_cast<std::size_t>(ne));
        back_z_.resize(static_cast<std::size_t>(nb));
        for (int k = 0; k < nb; ++k) back_z_[k] = x_[n.b[k]];
        for (int j = 0; j < ne; ++j) back_y_[j] = n.y[j] - dot(f + j * ld + ne, back_z_.data(), nb);
        lower_transpose_solve(f, ld, ne, back_y_.data());
        for (int k = 0; k < ne; ++k) x_[n.e[k]] = back_y_[k];
    }
}

double MultifrontalLaplace::solution(int cell) {
    require(cell >= 0 && cell < g_.size() && !back_done_.empty(), "MultifrontalLaplace::solution: forward first, a cell of the grid");
    if (!domain_[cell]) return 0.0;
    const int id = owner(cell);
    if (!back_done_[id]) back_substitute(id);
    return x_[cell];
}

const double* MultifrontalLaplace::solution() {
    require(!back_done_.empty(), "MultifrontalLaplace::solution: forward first");
    for (auto it = active_.rbegin(); it != active_.rend(); ++it)  // the root first
        if (!back_done_[*it]) back_substitute(*it);
    return x_.data();
}

}  // namespace coex
