# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""The CSS filter (estimator/css.py) frame after frame over a block, compiled.

:class:`CssCore` is :class:`estimator.css.CssFilter`'s per-frame logic line for line -- pose
acquisition from GPS, dead reckoning, the CTRA prediction in sub-steps, the chi-square gate, the
stacked GPS + CAN update in Joseph form, the lockout re-acquisition -- on C doubles instead of 6x6
numpy arrays, where numpy's per-call overhead costs more than the arithmetic. ``CssFilter.step``
stays the reference; the tests pin the two together (same initialisation frames, states within
rounding).
"""

from libc.math cimport atan2, ceil, copysign, cos, fmod, hypot, isfinite, sin, sqrt, M_PI, NAN, INFINITY

cdef double TWO_PI = 2.0 * M_PI
DEF DIM = 6

# what a frame's step produced (the same codes as estimator/css.py)
STATE, UNKNOWN, UNKNOWN_AT_FIX = 0, 1, 2


cdef inline double wrap_angle(double angle) nogil:
    """pi - ((pi - a) mod 2 pi), with Python's float modulo (the result in [0, 2 pi))."""
    cdef double r = fmod(M_PI - angle, TWO_PI)
    if r != 0.0:
        if r < 0.0:
            r += TWO_PI
    else:
        r = copysign(0.0, TWO_PI)
    return M_PI - r


cdef class CssCore:
    # configuration (estimator.css.CssConfig)
    cdef double gps_sigma_m, gps_gate, can_speed_sigma, can_yaw_rate_sigma_rad, can_max_age_s
    cdef double jerk_var, yaw_accel_var, position_noise, init_displacement_m, standing_speed
    cdef double dead_reckoning_after_s, dropout_s, max_predict_step_s
    cdef int max_consecutive_rejections
    # the filter
    cdef double x[DIM]
    cdef double P[DIM][DIM]
    cdef bint initialised, relative, has_acq, has_last_t, has_first_t, has_last_fix
    cdef double acq_x, acq_y, acq_yaw
    cdef long long acq_t, last_t, first_t, last_fix_t
    cdef int rejections_in_row
    # counters (estimator.css.CssStats, and what the Python side logs)
    cdef public long frames, fixes_seen, fixes_used, fixes_rejected, can_speed_used, can_yaw_rate_used
    cdef public long dropouts, resets, older_frames, lockouts, relative_starts
    cdef public double longest_gps_gap_s

    def __init__(self, config):
        self.gps_sigma_m = config.gps_sigma_m
        self.gps_gate = config.gps_gate
        self.can_speed_sigma = config.can_speed_sigma
        self.can_yaw_rate_sigma_rad = config.can_yaw_rate_sigma_deg * M_PI / 180.0
        self.can_max_age_s = config.can_max_age_s
        self.jerk_var = config.jerk_sigma * config.jerk_sigma
        self.yaw_accel_var = config.yaw_accel_sigma * config.yaw_accel_sigma
        self.position_noise = config.position_noise
        self.init_displacement_m = config.init_displacement_m
        self.standing_speed = config.standing_speed
        self.dead_reckoning_after_s = config.dead_reckoning_after_s
        self.dropout_s = config.dropout_s
        self.max_predict_step_s = config.max_predict_step_s
        self.max_consecutive_rejections = config.max_consecutive_rejections
        cdef int i, j
        for i in range(DIM):
            self.x[i] = 0.0
            for j in range(DIM):
                self.P[i][j] = 1.0 if i == j else 0.0

    @property
    def max_rejections(self):
        return self.max_consecutive_rejections

    def run(self, const long long[::1] t_ns, const double[::1] speed, const double[::1] speed_age,
            const double[::1] yaw_deg, const double[::1] yaw_age, const unsigned char[::1] has_fix,
            const long long[::1] fix_t, const double[::1] fix_x, const double[::1] fix_y,
            const double[:, :, ::1] cov, double[:, ::1] states, double[:, ::1] variances,
            unsigned char[:, ::1] flags, signed char[::1] kind):
        """Every frame of the block; *states*/*variances* (n, 6), *flags* (n, 3: GPS used, GPS
        rejected, relative frame) and *kind* (n,) are filled for the frames whose kind is STATE."""
        cdef Py_ssize_t f, i
        cdef int result
        cdef bint used, rejected
        for f in range(t_ns.shape[0]):
            result = self.advance(f, t_ns, speed, speed_age, yaw_deg, yaw_age, has_fix, fix_t, fix_x,
                                  fix_y, cov, &used, &rejected)
            kind[f] = result
            flags[f, 0] = used
            flags[f, 1] = rejected
            flags[f, 2] = self.relative
            if result == STATE:
                for i in range(DIM):
                    states[f, i] = self.x[i]
                    variances[f, i] = self.P[i][i]

    # -- one frame ---------------------------------------------------------------------------------

    cdef int advance(self, Py_ssize_t f, const long long[::1] t_ns, const double[::1] speed_in,
                     const double[::1] speed_age, const double[::1] yaw_deg, const double[::1] yaw_age,
                     const unsigned char[::1] has_fix, const long long[::1] fix_t,
                     const double[::1] fix_x, const double[::1] fix_y, const double[:, :, ::1] cov,
                     bint* used, bint* rejected):
        cdef long long t = t_ns[f]
        cdef double dt = 0.0 if not self.has_last_t else (t - self.last_t) * 1e-9
        cdef double limit, speed, yaw, gap
        cdef bint fix = has_fix[f]
        cdef double R[2][2]
        used[0] = False
        rejected[0] = False
        if not self.has_first_t:
            self.first_t = t
            self.has_first_t = True
        if dt >= 0.0:
            self.last_t = t
            self.has_last_t = True
        self.frames += 1
        # CAN speed and yaw rate only when received since the last frame
        limit = self.can_max_age_s if dt <= 0.0 else min(self.can_max_age_s, dt)
        speed = speed_in[f] if isfinite(speed_in[f]) and speed_age[f] <= limit else NAN
        yaw = yaw_deg[f] if isfinite(yaw_deg[f]) and yaw_age[f] <= limit else NAN
        yaw = yaw * M_PI / 180.0
        if fix:
            self.fixes_seen += 1
            self.fix_covariance(cov, f, R)
            if self.has_last_fix and self.initialised:
                gap = (fix_t[f] - self.last_fix_t) * 1e-9
                if gap > self.longest_gps_gap_s:
                    self.longest_gps_gap_s = gap
                if gap > self.dropout_s:
                    self.dropouts += 1
            self.last_fix_t = fix_t[f]
            self.has_last_fix = True
        if not self.initialised:
            return self.acquire(t, fix, fix_t[f], fix_x[f], fix_y[f], R, dt, speed, yaw, used)
        if dt < 0.0:
            self.older_frames += 1
            return STATE
        if dt > 0.0:
            self.predict(dt)
            if self.has_acq:
                self.acq_yaw += self.x[5] * dt
        self.update(t, fix, fix_t[f], fix_x[f], fix_y[f], R, speed, yaw, used, rejected)
        return STATE

    cdef void fix_covariance(self, const double[:, :, ::1] cov, Py_ssize_t f, double R[2][2]):
        """R of a fix: its covariance when finite and positive definite, else sigma^2 I."""
        cdef double a = cov[f, 0, 0], b = cov[f, 0, 1], c = cov[f, 1, 0], d = cov[f, 1, 1]
        cdef double s2 = self.gps_sigma_m * self.gps_sigma_m
        if isfinite(a) and isfinite(b) and isfinite(c) and isfinite(d) and a > 0.0 and a * d - b * c > 0.0:
            R[0][0], R[0][1], R[1][0], R[1][1] = a, b, c, d
        else:
            R[0][0], R[0][1], R[1][0], R[1][1] = s2, 0.0, 0.0, s2

    cdef int acquire(self, long long t, bint fix, long long ft, double fx, double fy, double R[2][2],
                     double dt, double speed, double yaw, bint* used):
        cdef bint standing
        cdef double dist, waited
        if self.has_acq and isfinite(yaw) and dt > 0.0:
            self.acq_yaw += yaw * dt
        if fix:
            standing = isfinite(speed) and speed < self.standing_speed
            if not self.has_acq or standing:
                self.set_anchor(fx, fy, ft)
            else:
                dist = hypot(fx - self.acq_x, fy - self.acq_y)
                if dist >= self.init_displacement_m:
                    self.start_from_gps(ft, fx, fy, R, speed, yaw, False)
                    used[0] = True
                    return STATE
            used[0] = True
            return UNKNOWN_AT_FIX
        waited = (t - (self.first_t if self.first_t != 0 else t)) * 1e-9
        if isfinite(speed) and not self.has_last_fix and waited >= self.dead_reckoning_after_s:
            self.start_relative(speed, yaw)
            return STATE
        return UNKNOWN

    cdef void set_anchor(self, double fx, double fy, long long ft):
        self.has_acq = True
        self.acq_x, self.acq_y, self.acq_t, self.acq_yaw = fx, fy, ft, 0.0

    cdef void start_from_gps(self, long long ft, double fx, double fy, double R[2][2], double speed,
                             double yaw, bint keep_dynamics):
        cdef double sigma = sqrt(0.5 * (R[0][0] + R[1][1]))
        cdef double dx = fx - self.acq_x, dy = fy - self.acq_y
        cdef double dist = hypot(dx, dy)
        cdef double elapsed = max((ft - self.acq_t) * 1e-9, 1e-3)
        cdef double turned = self.acq_yaw
        cdef double heading = wrap_angle(atan2(dy, dx) + 0.5 * turned)
        cdef double heading_var = 2.0 * (sigma / dist) * (sigma / dist) + (0.25 * turned) * (0.25 * turned)
        cdef double v, w, var_v, var_w
        cdef int i, j
        if keep_dynamics:
            self.x[0], self.x[1], self.x[2] = fx, fy, heading
            for i in range(DIM):
                for j in range(DIM):
                    if i < 3 or j < 3:
                        self.P[i][j] = 0.0
            self.P[0][0], self.P[1][1], self.P[2][2] = sigma * sigma, sigma * sigma, heading_var
            self.resets += 1
        else:
            v = speed if isfinite(speed) else dist / elapsed
            w = yaw if isfinite(yaw) else turned / elapsed
            self.x[0], self.x[1], self.x[2], self.x[3], self.x[4], self.x[5] = fx, fy, heading, v, 0.0, w
            var_v = self.can_speed_sigma * self.can_speed_sigma if isfinite(speed) else (2.0 * sigma / elapsed) ** 2
            var_w = self.can_yaw_rate_sigma_rad * self.can_yaw_rate_sigma_rad if isfinite(yaw) else 0.1
            for i in range(DIM):
                for j in range(DIM):
                    self.P[i][j] = 0.0
            self.P[0][0], self.P[1][1], self.P[2][2] = sigma * sigma, sigma * sigma, heading_var
            self.P[3][3], self.P[4][4], self.P[5][5] = var_v, 1.0, var_w
            self.fixes_used += 1
        self.initialised, self.relative = True, False
        self.has_acq = False
        self.rejections_in_row = 0

    cdef void start_relative(self, double speed, double yaw):
        cdef int i, j
        self.x[0], self.x[1], self.x[2], self.x[3], self.x[4] = 0.0, 0.0, 0.0, speed, 0.0
        self.x[5] = yaw if isfinite(yaw) else 0.0
        for i in range(DIM):
            for j in range(DIM):
                self.P[i][j] = 0.0
        self.P[3][3] = self.can_speed_sigma * self.can_speed_sigma
        self.P[4][4] = 1.0
        self.P[5][5] = 0.01
        self.initialised, self.relative = True, True
        self.relative_starts += 1

    # -- predict and update ------------------------------------------------------------------------

    cdef void predict(self, double dt):
        """x = f(x, dt); P = F P F' + Q, in sub-steps of at most max_predict_step_s."""
        cdef int steps = <int>max(1.0, ceil(dt / self.max_predict_step_s))
        cdef double h = dt / steps
        cdef double F[DIM][DIM]
        cdef double Q[DIM][DIM]
        cdef double FP[DIM][DIM]
        cdef double nx[DIM]
        cdef int step, i, j, k
        cdef double acc
        for step in range(steps):
            self.jacobian(h, F)
            self.process_noise(self.x[2], h, Q)
            self.transition(h, nx)
            for i in range(DIM):
                self.x[i] = nx[i]
            for i in range(DIM):  # FP = F P
                for j in range(DIM):
                    acc = 0.0
                    for k in range(DIM):
                        acc = acc + F[i][k] * self.P[k][j]
                    FP[i][j] = acc
            for i in range(DIM):  # P = FP F' + Q
                for j in range(DIM):
                    acc = 0.0
                    for k in range(DIM):
                        acc = acc + FP[i][k] * F[j][k]
                    self.P[i][j] = acc + Q[i][j]
            if self.x[3] < 0.0:  # a car braking to rest stops there
                self.x[3] = 0.0
                self.x[4] = max(self.x[4], 0.0)

    cdef void transition(self, double dt, double out[DIM]):
        cdef double px = self.x[0], py = self.x[1], h = self.x[2], v = self.x[3], a = self.x[4], w = self.x[5]
        cdef double h1 = h + w * dt, v1 = v + a * dt, s, hm
        if abs(w) > 1e-4:
            out[0] = px + (v1 * sin(h1) - v * sin(h)) / w + a * (cos(h1) - cos(h)) / (w * w)
            out[1] = py + (-v1 * cos(h1) + v * cos(h)) / w + a * (sin(h1) - sin(h)) / (w * w)
        else:
            s = v * dt + 0.5 * a * dt * dt
            hm = h + 0.5 * w * dt
            out[0] = px + s * cos(hm)
            out[1] = py + s * sin(hm)
        out[2] = wrap_angle(h1)
        out[3] = v1
        out[4] = a
        out[5] = w

    cdef void jacobian(self, double dt, double F[DIM][DIM]):
        cdef double h = self.x[2], v = self.x[3], a = self.x[4], w = self.x[5]
        cdef double s = v * dt + 0.5 * a * dt * dt
        cdef double hm = h + 0.5 * w * dt
        cdef double c = cos(hm), sn = sin(hm)
        cdef int i, j
        for i in range(DIM):
            for j in range(DIM):
                F[i][j] = 1.0 if i == j else 0.0
        F[0][2] = -s * sn
        F[0][3] = dt * c
        F[0][4] = 0.5 * dt * dt * c
        F[0][5] = -0.5 * dt * s * sn
        F[1][2] = s * c
        F[1][3] = dt * sn
        F[1][4] = 0.5 * dt * dt * sn
        F[1][5] = 0.5 * dt * s * c
        F[2][5] = dt
        F[3][4] = dt

    cdef void process_noise(self, double heading, double dt, double Q[DIM][DIM]):
        cdef double c = cos(heading), s = sin(heading)
        cdef double d2 = 0.5 * dt * dt, d3 = dt * dt * dt / 6.0
        cdef double G[DIM][2]
        cdef int i, j
        G[0][0], G[0][1] = d3 * c, 0.0
        G[1][0], G[1][1] = d3 * s, 0.0
        G[2][0], G[2][1] = 0.0, d2
        G[3][0], G[3][1] = d2, 0.0
        G[4][0], G[4][1] = dt, 0.0
        G[5][0], G[5][1] = 0.0, dt
        for i in range(DIM):
            for j in range(DIM):
                Q[i][j] = G[i][0] * self.jerk_var * G[j][0] + G[i][1] * self.yaw_accel_var * G[j][1]
        Q[0][0] += self.position_noise * dt
        Q[1][1] += self.position_noise * dt

    cdef void update(self, long long t, bint fix, long long ft, double fx, double fy, double R[2][2],
                     double speed, double yaw, bint* used, bint* rejected):
        """Gate the fix, then fuse the accepted measurements in one stacked EKF update."""
        cdef double H[4][DIM]
        cdef double Rm[4][4]
        cdef double z[4]
        cdef double hx[4]
        cdef int rows = 0, i, j
        cdef double tau, h, v, c, s, y0, y1, a, b, d, d2
        cdef double HP[2][DIM]
        cdef double S[2][2]
        cdef bint gps = False
        for i in range(4):
            for j in range(DIM):
                H[i][j] = 0.0
            for j in range(4):
                Rm[i][j] = 0.0
        if fix and not self.relative:
            tau = min(max((t - ft) * 1e-9, 0.0), 1.0)
            h, v = self.x[2], self.x[3]
            c, s = cos(h), sin(h)
            H[0][0] = 1.0
            H[1][1] = 1.0
            H[0][2], H[0][3] = v * tau * s, -tau * c
            H[1][2], H[1][3] = -v * tau * c, -tau * s
            hx[0] = self.x[0] - v * tau * c
            hx[1] = self.x[1] - v * tau * s
            y0, y1 = fx - hx[0], fy - hx[1]
            for i in range(2):  # S = (H P) H' + R
                for j in range(DIM):
                    HP[i][j] = dot_row_col(H[i], self.P, j)
            for i in range(2):
                for j in range(2):
                    S[i][j] = dot6(HP[i], H[j]) + R[i][j]
            a, b, d = S[0][0], S[0][1], S[1][1]
            d2 = (d * y0 * y0 - 2.0 * b * y0 * y1 + a * y1 * y1) / (a * d - b * b)
            if d2 <= self.gps_gate:
                gps = True
                z[0], z[1] = fx, fy
                Rm[0][0], Rm[0][1], Rm[1][0], Rm[1][1] = R[0][0], R[0][1], R[1][0], R[1][1]
                rows = 2
                used[0] = True
                self.rejections_in_row = 0
                self.has_acq = False
                self.fixes_used += 1
            else:
                rejected[0] = True
                self.fixes_rejected += 1
                self.rejections_in_row += 1
        elif fix and not self.has_acq:  # the first fix after dead reckoning: the anchor
            self.set_anchor(fx, fy, ft)
        if not gps:
            for j in range(DIM):
                H[0][j] = 0.0
                H[1][j] = 0.0
        if isfinite(speed):
            self.can_speed_used += 1
            H[rows][3] = 1.0
            Rm[rows][rows] = self.can_speed_sigma * self.can_speed_sigma
            z[rows] = speed
            hx[rows] = self.x[3]
            rows += 1
        if isfinite(yaw):
            self.can_yaw_rate_used += 1
            H[rows][5] = 1.0
            Rm[rows][rows] = self.can_yaw_rate_sigma_rad * self.can_yaw_rate_sigma_rad
            z[rows] = yaw
            hx[rows] = self.x[5]
            rows += 1
        if rows:
            self.fuse(rows, H, Rm, z, hx)
            self.x[2] = wrap_angle(self.x[2])
        self.check_lockout(fix, ft, fx, fy, R)

    cdef void fuse(self, int rows, double H[4][DIM], double R[4][4], double z[4], double hx[4]):
        """K = P H' S^-1, S = H P H' + R; x += K (z - h(x)); P = (I - K H) P (I - K H)' + K R K'."""
        cdef double PHT[DIM][4]
        cdef double S[4][4]
        cdef double SI[4][4]
        cdef double K[DIM][4]
        cdef double IKH[DIM][DIM]
        cdef double T[DIM][DIM]
        cdef double KR[DIM][4]
        cdef double y[4]
        cdef int i, j, k
        cdef double acc
        for i in range(DIM):
            for j in range(rows):
                acc = 0.0
                for k in range(DIM):
                    acc = acc + self.P[i][k] * H[j][k]
                PHT[i][j] = acc
        for i in range(rows):
            for j in range(rows):
                acc = 0.0
                for k in range(DIM):
                    acc = acc + H[i][k] * PHT[k][j]
                S[i][j] = acc + R[i][j]
        invert(rows, S, SI)
        for i in range(DIM):
            for j in range(rows):
                acc = 0.0
                for k in range(rows):
                    acc = acc + PHT[i][k] * SI[k][j]
                K[i][j] = acc
        for j in range(rows):
            y[j] = z[j] - hx[j]
        for i in range(DIM):
            acc = 0.0
            for k in range(rows):
                acc = acc + K[i][k] * y[k]
            self.x[i] = self.x[i] + acc
        for i in range(DIM):
            for j in range(DIM):
                acc = 0.0
                for k in range(rows):
                    acc = acc + K[i][k] * H[k][j]
                IKH[i][j] = (1.0 if i == j else 0.0) - acc
        for i in range(DIM):  # T = (I - K H) P
            for j in range(DIM):
                acc = 0.0
                for k in range(DIM):
                    acc = acc + IKH[i][k] * self.P[k][j]
                T[i][j] = acc
        for i in range(DIM):  # KR = K R
            for j in range(rows):
                acc = 0.0
                for k in range(rows):
                    acc = acc + K[i][k] * R[k][j]
                KR[i][j] = acc
        for i in range(DIM):  # P = T (I - K H)' + KR K'
            for j in range(DIM):
                acc = 0.0
                for k in range(DIM):
                    acc = acc + T[i][k] * IKH[j][k]
                for k in range(rows):
                    acc = acc + KR[i][k] * K[j][k]
                self.P[i][j] = acc

    cdef void check_lockout(self, bint fix, long long ft, double fx, double fy, double R[2][2]):
        """Too many rejections in a row, or a pending re-acquisition: restart the pose from GPS."""
        if fix and self.rejections_in_row >= self.max_consecutive_rejections:
            self.lockouts += 1
            self.set_anchor(fx, fy, ft)
            self.rejections_in_row = 0
        if not self.has_acq or not fix or ft == self.acq_t:
            return
        if hypot(fx - self.acq_x, fy - self.acq_y) >= self.init_displacement_m:
            self.start_from_gps(ft, fx, fy, R, NAN, NAN, True)


cdef inline double dot6(double a[DIM], double b[DIM]):
    cdef double acc = 0.0
    cdef int k
    for k in range(DIM):
        acc = acc + a[k] * b[k]
    return acc


cdef inline double dot_row_col(double row[DIM], double M[DIM][DIM], int j):
    cdef double acc = 0.0
    cdef int k
    for k in range(DIM):
        acc = acc + row[k] * M[k][j]
    return acc


cdef void invert(int n, double A[4][4], double out[4][4]):
    """Gauss-Jordan with partial pivoting (n <= 4; S is symmetric positive definite)."""
    cdef double M[4][8]
    cdef int i, j, k, pivot
    cdef double best, factor, tmp
    for i in range(n):
        for j in range(n):
            M[i][j] = A[i][j]
            M[i][n + j] = 1.0 if i == j else 0.0
    for k in range(n):
        pivot = k
        best = abs(M[k][k])
        for i in range(k + 1, n):
            if abs(M[i][k]) > best:
                best = abs(M[i][k])
                pivot = i
        if pivot != k:
            for j in range(2 * n):
                tmp = M[k][j]
                M[k][j] = M[pivot][j]
                M[pivot][j] = tmp
        factor = M[k][k]
        for j in range(2 * n):
            M[k][j] = M[k][j] / factor
        for i in range(n):
            if i != k:
                factor = M[i][k]
                for j in range(2 * n):
                    M[i][j] = M[i][j] - factor * M[k][j]
    for i in range(n):
        for j in range(n):
            out[i][j] = M[i][n + j]
