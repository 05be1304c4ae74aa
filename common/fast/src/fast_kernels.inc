// The fast renderer's vector loops, included by fast_render.cpp once for each vector path
// (SSE2, AVX2, AVX-512), each time in a namespace of its own compiled for that path's
// instructions (`#pragma GCC target`), so that one binary carries all three and the CPU's
// best is chosen when a frame starts (vector_path.hpp says how, and how to force one).
// Everything these loops call is inlined into them, so each path's copy is built from the
// same IEEE operations in the same order, only wider, and with -ffp-contract=off no
// multiply-add is fused in any: all three paths draw render()'s image bit for bit.
// Not a header: it has no guard, and it belongs to fast_render.cpp alone.

/// Per vertex: camera space, clip space, the divide, the viewport and snapping, as
/// object_in_camera(), to_screen() and scan_triangle() do it, and whether the fixed-point
/// path may take it (finite, inside the near and far planes, |grid coordinate| < 2^23).
template <bool Perspective>
void transform_vertices(const FastMesh& m, const glm::mat4& model_to_camera,
                        const glm::mat4& camera_to_clip, float width, float height, float scale, std::size_t begin,
                        std::size_t end, ObjectFrame& f) {
    // Local copies: the vectoriser then keeps them in registers.
    const glm::mat4 M = model_to_camera, Q = camera_to_clip;
    const Viewport viewport{static_cast<int>(width), static_cast<int>(height)};
    const float* __restrict xs = m.x.data();
    const float* __restrict ys = m.y.data();
    const float* __restrict zs = m.z.data();
    Vec4* __restrict camera = f.camera.data();
    ObjectFrame::ScreenPoint* __restrict screen = f.screen.data();
    float* __restrict inv_w = f.inv_w.data();
    const float limit = 8388608.0f;  // 2^23
    // No iteration depends on another (the pointers alias nothing), which GCC cannot prove
    // for this many arrays: say so, so that it vectorises without run-time alias checks.
    // (`GCC ivdep`, not `omp simd`, which would keep the course's vectors in memory.)
#pragma GCC ivdep
    for (std::size_t i = begin; i < end; ++i) {
        // object_in_camera()'s two products and to_screen(), the course's own functions.
        const glm::vec4 p = M * glm::vec4(xs[i], ys[i], zs[i], 1.0f);
        const glm::vec4 q = Q * p;
        camera[i] = {p.x, p.y, p.z, 0.0f};
        const int finite = (std::fabs(q.x) <= FLT_MAX) & (std::fabs(q.y) <= FLT_MAX) &
                           (std::fabs(q.z) <= FLT_MAX) & (std::fabs(q.w) <= FLT_MAX);
        const int inside = (q.z >= -q.w) & (q.z <= q.w) & (q.w >= min_clip_w);
        const ScreenVertex v =
            to_screen(q, viewport, Perspective ? ProjectionKind::perspective : ProjectionKind::orthographic);
        const float sx = v.x, sy = v.y, iw = v.inv_w, key = v.depth;
        // snap() on the grid of `scale` steps per pixel, in integers (raster.hpp's grid_round()).
        const float vx = sx * scale, vy = sy * scale;
        const int in_grid = (std::fabs(vx) < limit) & (std::fabs(vy) < limit) & (std::fabs(key) <= FLT_MAX) &
                            (std::fabs(iw) <= FLT_MAX);
        const float sxc = in_grid ? vx : 0.0f, syc = in_grid ? vy : 0.0f;
        const std::int32_t ix = grid_round(sxc), iy = grid_round(syc);
        const int on_grid = (ix < (1 << 23)) & (ix > -(1 << 23)) & (iy < (1 << 23)) & (iy > -(1 << 23));
        // How many of the fixed-point path's four conditions hold (finite; inside near and
        // far; on the float grid; the snapped position within ±2^23 grid units): fast_vertex
        // when all do. A count, because GCC vectorises a sum of conditions, not a conjunction.
        screen[i] = {ix, iy, key, finite + inside + in_grid + on_grid};
        inv_w[i] = iw;
    }
}

/// Per normal: normal_matrix(model→camera) · n, then safe_normalize(), as object_in_camera().
void transform_normals(const FastMesh& m, const glm::mat3& normal_to_camera, std::size_t begin, std::size_t end,
                       ObjectFrame& f) {
    const glm::mat3 N = normal_to_camera;  // a local copy: kept in registers
    const float* __restrict xs = m.nx.data();
    const float* __restrict ys = m.ny.data();
    const float* __restrict zs = m.nz.data();
    Vec4* __restrict out = f.normal.data();
#pragma GCC ivdep
    for (std::size_t i = begin; i < end; ++i) {
        const glm::vec3 n = safe_normalize(N * glm::vec3(xs[i], ys[i], zs[i]));
        out[i] = {n.x, n.y, n.z, 0.0f};
    }
}

/// The cull tests of `n` ≤ ClassifiedBlock::size triangles at once (vectorised: gathers of
/// their corners), in the order the scalar path applies them: off the fixed-point path,
/// zero area, culled by the scene, a back face of a closed mesh, a box that holds no pixel
/// centre.
void classify_triangles(const ObjectFrame::ScreenPoint* __restrict screen,
                                            const std::array<int, 3>* __restrict corners, int n, int bits, int width,
                                            int height, std::int32_t scene_cull, std::int32_t cull_back,
                                            std::int32_t back_positive, std::int32_t cull_small,
                                            ClassifiedBlock& block) {
    std::int32_t* __restrict out = block.classes.data();
    std::int32_t* __restrict box_c0 = block.c0.data();
    std::int32_t* __restrict box_c1 = block.c1.data();
    std::int32_t* __restrict box_r0 = block.r0.data();
    std::int32_t* __restrict box_r1 = block.r1.data();
    std::int32_t* __restrict corner0 = block.i0.data();
    std::int32_t* __restrict corner1 = block.i1.data();
    std::int32_t* __restrict corner2 = block.i2.data();
#pragma omp simd
    for (int i = 0; i < n; ++i) {
        const int i0 = corners[i][0], i1 = corners[i][1], i2 = corners[i][2];
        const std::int32_t ax = screen[i0].gx, ay = screen[i0].gy, bx = screen[i1].gx, by = screen[i1].gy;
        const std::int32_t cx = screen[i2].gx, cy = screen[i2].gy;
        const std::int32_t all_fast = (screen[i0].fast + screen[i1].fast + screen[i2].fast) == 3 * fast_vertex;
        const std::int64_t area = std::int64_t(bx - ax) * (cy - ay) - std::int64_t(cx - ax) * (by - ay);
        const std::int32_t positive = area > 0, zero = area == 0;
        // [fast_cull_small]
        // grid_first_centre() of the box's corners, in 32 bits (|g| < 2^23 on this path).
        const std::int32_t x_min = std::min(std::min(ax, bx), cx), x_max = std::max(std::max(ax, bx), cx);
        const std::int32_t y_min = std::min(std::min(ay, by), cy), y_max = std::max(std::max(ay, by), cy);
        const std::int32_t c0 = std::clamp(grid_first_centre_unclamped(x_min, bits), 0, width);
        const std::int32_t c1 = std::clamp(grid_first_centre_unclamped(x_max, bits), 0, width);
        const std::int32_t r0 = std::clamp(grid_first_centre_unclamped(y_min, bits), 0, height);
        const std::int32_t r1 = std::clamp(grid_first_centre_unclamped(y_max, bits), 0, height);
        const std::int32_t empty = (c0 >= c1) | (r0 >= r1);
        std::int32_t k = survives;
        k = (cull_small & empty) ? box_empty : k;
        k = (cull_back & (positive == back_positive)) ? back_culled : k;
        k = (scene_cull & positive) ? scene_culled : k;
        k = zero ? degenerate_area : k;
        k = all_fast ? k : needs_slow_path;
        // [fast_cull_small]
        out[i] = k;
        box_c0[i] = c0, box_c1[i] = c1, box_r0[i] = r0, box_r1[i] = r1;
        corner0[i] = i0, corner1[i] = i1, corner2[i] = i2;
    }
}

/// The covered centres of the block's kept triangles whose box holds at most 2 × 2 centres
/// (small_box_mask(), all at once in a vector loop), in `small_mask`, in the order of `kept`.
void small_box_masks(const ObjectFrame::ScreenPoint* __restrict screen, int count, int bits,
                                         ClassifiedBlock& block) {
    const std::int32_t* __restrict kept = block.kept.data();
    const std::int32_t* __restrict classes = block.classes.data();
    const std::int32_t* __restrict c0s = block.c0.data();
    const std::int32_t* __restrict c1s = block.c1.data();
    const std::int32_t* __restrict r0s = block.r0.data();
    const std::int32_t* __restrict r1s = block.r1.data();
    // The corners one array each: GCC gathers from these, not through std::array<int, 3>.
    const std::int32_t* __restrict corner0 = block.i0.data();
    const std::int32_t* __restrict corner1 = block.i1.data();
    const std::int32_t* __restrict corner2 = block.i2.data();
    std::int32_t* __restrict out = block.small_mask.data();
#pragma omp simd
    for (int j = 0; j < count; ++j) {
        const int i = kept[j];
        const int i0 = corner0[i], i1 = corner1[i], i2 = corner2[i];
        const std::int32_t c0 = c0s[i], r0 = r0s[i];
        const std::int32_t mask = small_box_mask(screen[i0].gx, screen[i0].gy, screen[i1].gx, screen[i1].gy,
                                                 screen[i2].gx, screen[i2].gy, c0, c1s[i] - c0, r0, r1s[i] - r0, bits);
        out[j] = classes[i] == survives ? mask : -1;
    }
}

/// The vectorised Phong lights [l0, l0 + NL) over `n` pixels of a batch in structure of
/// arrays: illumination() (shading.hpp) built from its own terms, on vectors of the batch's
/// pixels — except the specular terms, which it leaves out where they are provably below
/// half an ulp of the colour; a pixel where one may not be is flagged for replay(), which
/// adds them.
template <int NL, bool Blinn, bool Tex, bool First, bool Last>
void phong_pass(const PhongKernel& K, int l0, int n, TileScratch& s) {
    const float* __restrict px = s.px.data();
    const float* __restrict py = s.py.data();
    const float* __restrict pz = s.pz.data();
    float* __restrict snx = s.nx.data();
    float* __restrict sny = s.ny.data();
    float* __restrict snz = s.nz.data();
    float* __restrict sox = s.ox.data();
    float* __restrict soy = s.oy.data();
    float* __restrict soz = s.oz.data();
    const float* __restrict ar = s.ar.data();
    const float* __restrict ag = s.ag.data();
    const float* __restrict ab = s.ab.data();
    float* __restrict cr_ = s.cr.data();
    float* __restrict cg_ = s.cg.data();
    float* __restrict cb_ = s.cb.data();
    float* __restrict view_ = s.view.data();
    float* __restrict flag_ = s.flag.data();
    float* __restrict ndl_ = s.ndl.data();
    float* __restrict cs_ = s.cs.data();
    const std::size_t stride = static_cast<std::size_t>(s.capacity);
    constexpr SpecularModel model = Blinn ? SpecularModel::blinn_phong : SpecularModel::phong;
    constexpr int NLa = NL > 0 ? NL : 1;
    // Locals, not the kernel's members: the vectoriser then keeps them in registers.
    float position[NLa][3], radiance[NLa][3], off[NLa][3];
    float has_spec[NLa];
    float bias[NLa];
    for (int l = 0; l < NL; ++l) {
        const LightTerms& L = K.lights[static_cast<std::size_t>(l0 + l)];
        for (int c = 0; c < 3; ++c)
            position[l][c] = L.light.position[c], radiance[l][c] = L.light.radiance[c], off[l][c] = L.off[c];
        has_spec[l] = L.has_spec ? 1.0f : 0.0f;
        bias[l] = L.bias;
    }
    const Material material = K.material;
    const glm::vec3 ambient_light = K.ambient_light;
    const float rho = material.shininess;
    // `GCC ivdep`, not `omp simd`: no iteration depends on another, and the course's terms
    // take their vectors by reference, which `omp simd` would keep in memory, a copy a lane.
#pragma GCC ivdep
    for (int i = 0; i < n; ++i) {
        // Flags are floats 0 or 1, conditions float compares: what GCC vectorises.
        const glm::vec3 p(px[i], py[i], pz[i]);
        const glm::vec3 albedo(Tex ? ar[i] : 1.0f, Tex ? ag[i] : 1.0f, Tex ? ab[i] : 1.0f);
        float nx, ny, nz, ox, oy, oz, cr, cg, cb, view, flag;
        if constexpr (First) {
            const glm::vec3 unit = safe_normalize(glm::vec3(snx[i], sny[i], snz[i]));  // phong_fragment()'s
            nx = unit.x, ny = unit.y, nz = unit.z;
            const glm::vec3 eye = view_direction(p);
            ox = eye.x, oy = eye.y, oz = eye.z;
            view = glm::dot(eye, eye) > 0.0f ? 1.0f : 0.0f;
            const glm::vec3 ambient = ambient_term(material, albedo, ambient_light);
            cr = ambient.x, cg = ambient.y, cb = ambient.z;
            flag = 0.0f;
        } else {
            nx = snx[i], ny = sny[i], nz = snz[i];
            ox = sox[i], oy = soy[i], oz = soz[i];
            cr = cr_[i], cg = cg_[i], cb = cb_[i];
            view = view_[i], flag = flag_[i];
        }
        const glm::vec3 nrm(nx, ny, nz), o(ox, oy, oz);
#pragma GCC unroll 4
        for (int l = 0; l < NL; ++l) {
            const glm::vec3 dir = light_direction(glm::vec3(position[l][0], position[l][1], position[l][2]), p);
            const float n_dot_l = glm::dot(nrm, dir);
            const bool lit = n_dot_l > 0.0f;
            const glm::vec3 diffuse =
                diffuse_term(material, albedo, glm::vec3(radiance[l][0], radiance[l][1], radiance[l][2]), n_dot_l);
            cr = lit ? cr + diffuse.x : cr, cg = lit ? cg + diffuse.y : cg, cb = lit ? cb + diffuse.z : cb;
            // [fast_specular_flag]
            const float cosine = specular_cosine(model, nrm, dir, o, n_dot_l);
            // The flag as float arithmetic: GCC does not vectorise this loop when the bools
            // of several compares are combined into one mask.
            const float matters =
                highlight_may_matter(bias[l], rho, off[l][0], off[l][1], off[l][2], cr, cg, cb, cosine);
            const float highlight = highlight_on(lit, view, cosine, has_spec[l]);
            flag = std::max(flag, matters * highlight);
            // [fast_specular_flag]
            ndl_[static_cast<std::size_t>(l0 + l) * stride + static_cast<std::size_t>(i)] = n_dot_l;
            cs_[static_cast<std::size_t>(l0 + l) * stride + static_cast<std::size_t>(i)] = cosine;
        }
        if constexpr (!Last) {
            snx[i] = nx, sny[i] = ny, snz[i] = nz;
            sox[i] = ox, soy[i] = oy, soz[i] = oz;
        } else {
            cr = clamp_channel(cr), cg = clamp_channel(cg), cb = clamp_channel(cb);
        }
        view_[i] = view;
        cr_[i] = cr, cg_[i] = cg, cb_[i] = cb;
        flag_[i] = flag;
    }
}

/// replay()'s start for pixels [begin, end) of a batch: the ambient term, as illumination()
/// starts its sum.
template <bool Tex>
void replay_ambient(const PhongKernel& K, int begin, int end, TileScratch& s) {
    const float* __restrict ar = s.ar.data();
    const float* __restrict ag = s.ag.data();
    const float* __restrict ab = s.ab.data();
    float* __restrict cr = s.cr.data();
    float* __restrict cg = s.cg.data();
    float* __restrict cb = s.cb.data();
    const Material material = K.material;
    const glm::vec3 ambient_light = K.ambient_light;
#pragma GCC ivdep
    for (int i = begin; i < end; ++i) {
        const glm::vec3 albedo(Tex ? ar[i] : 1.0f, Tex ? ag[i] : 1.0f, Tex ? ab[i] : 1.0f);
        const glm::vec3 c = ambient_term(material, albedo, ambient_light);
        cr[i] = c.x, cg[i] = c.y, cb[i] = c.z;
    }
}

/// replay()'s first half of light `l` for pixels [begin, end): its diffuse term added where
/// n·l > 0, and `want` set to 1 where a flagged pixel's highlight may change the sum so far
/// (highlight_may_matter() on the colour as it now is), 0 elsewhere.
template <bool Tex>
void replay_diffuse(const PhongKernel& K, int l, int begin, int end, TileScratch& s) {
    const float* __restrict ar = s.ar.data();
    const float* __restrict ag = s.ag.data();
    const float* __restrict ab = s.ab.data();
    float* __restrict cr = s.cr.data();
    float* __restrict cg = s.cg.data();
    float* __restrict cb = s.cb.data();
    const float* __restrict view = s.view.data();
    const float* __restrict flag = s.flag.data();
    float* __restrict want = s.want.data();
    const std::size_t stride = static_cast<std::size_t>(s.capacity);
    const float* __restrict ndl = s.ndl.data() + static_cast<std::size_t>(l) * stride;
    const float* __restrict cs = s.cs.data() + static_cast<std::size_t>(l) * stride;
    const LightTerms& L = K.lights[static_cast<std::size_t>(l)];
    const Material material = K.material;
    const glm::vec3 radiance = L.light.radiance, off = L.off;
    const float has_spec = L.has_spec ? 1.0f : 0.0f;
    const float bias = L.bias, rho = material.shininess;
#pragma GCC ivdep
    for (int i = begin; i < end; ++i) {
        const glm::vec3 albedo(Tex ? ar[i] : 1.0f, Tex ? ag[i] : 1.0f, Tex ? ab[i] : 1.0f);
        const float n_dot_l = ndl[i];
        const bool lit = n_dot_l > 0.0f;
        const glm::vec3 diffuse = diffuse_term(material, albedo, radiance, n_dot_l);
        float r = cr[i], g = cg[i], b = cb[i];
        r = lit ? r + diffuse.x : r, g = lit ? g + diffuse.y : g, b = lit ? b + diffuse.z : b;
        cr[i] = r, cg[i] = g, cb[i] = b;
        const float cosine = cs[i];
        const float matters = highlight_may_matter(bias, rho, off.x, off.y, off.z, r, g, b, cosine);
        want[i] = flag[i] * highlight_on(lit, view[i], cosine, has_spec) * matters;
    }
}

/// replay()'s second half of light `l`: its specular term added where `want` is set, from
/// the power `power` holds there (specular_term() with the power taken before).
void replay_specular(const PhongKernel& K, int l, int begin, int end, TileScratch& s) {
    float* __restrict cr = s.cr.data();
    float* __restrict cg = s.cg.data();
    float* __restrict cb = s.cb.data();
    const float* __restrict want = s.want.data();
    const float* __restrict power = s.power.data();
    const Material material = K.material;
    const glm::vec3 radiance = K.lights[static_cast<std::size_t>(l)].light.radiance;
#pragma GCC ivdep
    for (int i = begin; i < end; ++i) {
        const glm::vec3 specular = specular_term<PowerTaken>(material, radiance, power[i]);
        const bool add = want[i] > 0.0f;
        cr[i] = add ? cr[i] + specular.x : cr[i];
        cg[i] = add ? cg[i] + specular.y : cg[i];
        cb[i] = add ? cb[i] + specular.z : cb[i];
    }
}

/// The colours of pixels [begin, end) as glm::clamp(c, 0, 1) leaves them.
void clamp_colours(int begin, int end, TileScratch& s) {
    float* __restrict cr = s.cr.data();
    float* __restrict cg = s.cg.data();
    float* __restrict cb = s.cb.data();
#pragma GCC ivdep
    for (int i = begin; i < end; ++i) {
        cr[i] = clamp_channel(cr[i]);
        cg[i] = clamp_channel(cg[i]);
        cb[i] = clamp_channel(cb[i]);
    }
}

/// Phong shading's inputs at `count` consecutive pixels from a run's first (one triangle;
/// the run rounded up to whole vectors, run_padding), from the weights the scan stored there
/// (`B*`: the run's first pixel in the weight arrays): the perspective divide, then position
/// and normal interpolated (interpolate()), into the batch's arrays from `at`.
template <bool Perspective>
void interpolate_run(const float* __restrict P, const float* __restrict N,
                                         const float* __restrict Bx, const float* __restrict By,
                                         const float* __restrict Bz, int count, TileScratch& s, int at) {
    float* __restrict px = s.px.data() + at;
    float* __restrict py = s.py.data() + at;
    float* __restrict pz = s.pz.data() + at;
    float* __restrict nx = s.nx.data() + at;
    float* __restrict ny = s.ny.data() + at;
    float* __restrict nz = s.nz.data() + at;
    const std::array<glm::vec3, 3> position{corner(P, 0), corner(P, 1), corner(P, 2)};
    const std::array<glm::vec3, 3> normal{corner(N, 0), corner(N, 1), corner(N, 2)};
#pragma GCC ivdep
    for (int j = 0; j < count; ++j) {
        // stored_weights() and interpolate(), the course's blend.
        const glm::vec3 b(Bx[j], By[j], Bz[j]);
        const glm::vec3 bary = Perspective ? b / (b.x + b.y + b.z) : b;
        const glm::vec3 p = interpolate(position, bary), n = interpolate(normal, bary);
        px[j] = p.x, py[j] = p.y, pz[j] = p.z;
        nx[j] = n.x, ny[j] = n.y, nz[j] = n.z;
    }
}

/// scan_triangle()'s depth test along `n` pixels of a span, k0 steps from its first centre, as
/// selects so that it runs as a vector loop: the depth z0 + k·dz (float steps from the span's
/// first centre) where it is nearer, and there the triangle `id` and its weights b0 + k·db.
/// The loop runs over `lanes` ≥ n pixels (whole vectors, so that a short span takes it too);
/// the ones past the span are written back as they were.
void depth_test_span(float* __restrict d, std::int32_t* __restrict v, float* __restrict bx,
                                         float* __restrict by, float* __restrict bz, int n, int lanes, int k0, float z0,
                                         float dz, std::int32_t id, glm::vec3 b0, const float (&db)[3]) {
    const float b0x = b0.x, b0y = b0.y, b0z = b0.z, dbx = db[0], dby = db[1], dbz = db[2];
#pragma omp simd
    for (int j = 0; j < lanes; ++j) {
        const float k = static_cast<float>(k0 + j);
        const float z = z0 + dz * k;
        const bool nearer = (j < n) & (z > d[j]);
        d[j] = nearer ? z : d[j];
        v[j] = nearer ? id : v[j];
        bx[j] = nearer ? b0x + dbx * k : bx[j];
        by[j] = nearer ? b0y + dby * k : by[j];
        bz[j] = nearer ? b0z + dbz * k : bz[j];
    }
}

/// The first `n` colours of a batch as to_8bit() quantises them, into its 8-bit pixels.
void colour_bytes(int n, TileScratch& s) {
    const float* __restrict cr = s.cr.data();
    const float* __restrict cg = s.cg.data();
    const float* __restrict cb = s.cb.data();
    std::uint8_t* __restrict out = &s.rgb8.data()->r;
#pragma GCC ivdep
    for (int i = 0; i < n; ++i) {
        out[3 * i] = to_8bit(cr[i]);
        out[3 * i + 1] = to_8bit(cg[i]);
        out[3 * i + 2] = to_8bit(cb[i]);
    }
}

/// The first and one past the last of the first `n` pixels of a batch that are flagged for
/// replay(), or an empty range: a vector loop's reductions, not a scan a pixel at a time.
std::pair<int, int> flagged_range(int n, const TileScratch& s) {
    const float* __restrict flag = s.flag.data();
    int first = n, last = -1;
#pragma omp simd reduction(min : first) reduction(max : last)
    for (int i = 0; i < n; ++i) {
        const bool flagged = flag[i] > 0.0f;
        first = std::min(first, flagged ? i : n);
        last = std::max(last, flagged ? i : -1);
    }
    return {first, last + 1};
}

/// Writes a finished tile to the output, once: its colours (unless shading wrote them there) (quantised by the course's
/// to_8bit(), as Framebuffer::to_image() does, or as floats) and, with `depth`, its depth
/// keys where spans reached, "nothing drawn" elsewhere.
void resolve_tile(const TileView& T, const FrameOutput& out, bool depth) {
    for (int j = 0; j < T.h; ++j) {
        const std::size_t at = static_cast<std::size_t>(T.y0 + j) * static_cast<std::size_t>(out.width) +
                               static_cast<std::size_t>(T.x0);
        const glm::vec3* __restrict c = T.color + static_cast<std::size_t>(j) * static_cast<std::size_t>(T.w);
        if (out.rgb && !T.rgb) {
            Rgb8* __restrict o = out.rgb + at;
            for (int i = 0; i < T.w; ++i) o[i] = {to_8bit(c[i].x), to_8bit(c[i].y), to_8bit(c[i].z)};
        }
        if (out.color) std::copy(c, c + T.w, out.color + at);
        if (depth && out.depth) {
            constexpr float nothing = -std::numeric_limits<float>::infinity();
            float* o = out.depth + at;
            const float* d = T.depth + static_cast<std::size_t>(j) * static_cast<std::size_t>(T.w);
            const int lo = T.lo_of(j), hi = std::max(lo, T.hi_of(j));
            std::fill(o, o + lo, nothing);
            std::copy(d + lo, d + hi, o + lo);
            std::fill(o + hi, o + T.w, nothing);
        }
    }
}
