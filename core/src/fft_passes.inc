// The radix-2–5 butterflies and the strided pass of fft.cpp, written once for any vector width and
// included once per width (AVX: 2 complex numbers per vector; AVX-512: 4), inside a namespace that
// defines, for its width:
//   V, kLanes (complex numbers per V), Twiddle {V re, im}, SWAYLAB_VEC (the target attribute),
//   load, store, broadcast, add, sub, scale (c·a), mulTw (a·w, not fused), timesMinusI.
// The operations and their order are those of the scalar pass() (fft.cpp): results are bit-identical
// whatever the width (tested).

// One butterfly of radix R on a[0..R) (kLanes at a time), twiddles w[0..R−1) for outputs 1..R−1.
template <unsigned R>
SWAYLAB_VEC inline void butterfly(const V* a, const Twiddle* w, V* out) {
    if constexpr (R == 2) {
        out[0] = add(a[0], a[1]);
        out[1] = mulTw(sub(a[0], a[1]), w[0]);
    } else if constexpr (R == 4) {
        const V s02 = add(a[0], a[2]), d02 = sub(a[0], a[2]), s13 = add(a[1], a[3]),
                d13 = timesMinusI(sub(a[1], a[3]));
        out[0] = add(s02, s13);
        out[1] = mulTw(add(d02, d13), w[0]);
        out[2] = mulTw(sub(s02, s13), w[1]);
        out[3] = mulTw(sub(d02, d13), w[2]);
    } else if constexpr (R == 3) {
        constexpr double h = 0.86602540378443864676;  // sin(2π/3)
        const V t1 = add(a[1], a[2]), t2 = sub(a[0], scale(0.5, t1)),
                t3 = timesMinusI(scale(h, sub(a[1], a[2])));
        out[0] = add(a[0], t1);
        out[1] = mulTw(add(t2, t3), w[0]);
        out[2] = mulTw(sub(t2, t3), w[1]);
    } else {
        static_assert(R == 5);
        constexpr double c1 = 0.30901699437494742410, c2 = -0.80901699437494742410;
        constexpr double s1 = 0.95105651629515357212, s2 = 0.58778525229247312917;
        const V t1 = add(a[1], a[4]), t2 = add(a[2], a[3]), t3 = sub(a[1], a[4]), t4 = sub(a[2], a[3]);
        const V m1 = add(add(a[0], scale(c1, t1)), scale(c2, t2)),
                m2 = add(add(a[0], scale(c2, t1)), scale(c1, t2));
        const V n1 = timesMinusI(add(scale(s1, t3), scale(s2, t4))),
                n2 = timesMinusI(sub(scale(s2, t3), scale(s1, t4)));
        out[0] = add(add(a[0], t1), t2);
        out[1] = mulTw(add(m1, n1), w[0]);
        out[2] = mulTw(add(m2, n2), w[1]);
        out[3] = mulTw(sub(m2, n2), w[2]);
        out[4] = mulTw(sub(m1, n1), w[3]);
    }
}

// A pass with stride s a multiple of kLanes: the butterflies q..q+kLanes−1 share their twiddles.
template <unsigned R>
SWAYLAB_VEC void passStrided(const Stage& st, const cd* x, cd* y) {
    const std::size_t m = st.m, s = st.s, sm = s * m;
    for (std::size_t p = 0; p < m; ++p) {
        Twiddle w[R - 1];
        for (unsigned k = 0; k + 1 < R; ++k) w[k] = broadcast(st.tw[(R - 1) * p + k]);
        const cd* a = x + s * p;
        cd* b = y + s * R * p;
        for (std::size_t q = 0; q < s; q += kLanes) {
            V in[R], out[R];
            for (unsigned j = 0; j < R; ++j) in[j] = load(a + q + j * sm);
            butterfly<R>(in, w, out);
            for (unsigned k = 0; k < R; ++k) store(b + q + k * s, out[k]);
        }
    }
}

// The strided pass for the radix of `st` (2–5); false for another radix.
SWAYLAB_VEC inline bool passStridedAnyRadix(const Stage& st, const cd* x, cd* y) {
    switch (st.radix) {
        case 2:
            passStrided<2>(st, x, y);
            return true;
        case 3:
            passStrided<3>(st, x, y);
            return true;
        case 4:
            passStrided<4>(st, x, y);
            return true;
        case 5:
            passStrided<5>(st, x, y);
            return true;
        default:
            return false;
    }
}
