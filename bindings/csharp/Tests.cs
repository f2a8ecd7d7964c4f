// The C# binding's tests (Mono: mcs, mono). Prints "N passed, N failed";
// exits non-zero on a failure.
using System;
using System.Diagnostics;
using Posetween;

static class Tests
{
    static int passed, failed;

    static void Check(bool ok, string what)
    {
        if (ok) { passed++; return; }
        failed++;
        Console.Error.WriteLine("failed: " + what);
    }

    static void Throws(Action f, Status expected, string what, string says = null)
    {
        try { f(); Check(false, what + " (no exception)"); }
        catch (PosetweenException e) { Check(e.Status == expected && (says == null || e.Message.Contains(says)), what + ": " + e.Status + " " + e.Message); }
    }

    // x -> R x + t, R a rotation of `angle` about the unit axis (Rodrigues), row-major.
    static double[] Pose(double angle, double ax, double ay, double az, double tx, double ty, double tz)
    {
        double c = Math.Cos(angle), s = Math.Sin(angle), k = 1 - c;
        return new[] {
            c + ax * ax * k, ax * ay * k - az * s, ax * az * k + ay * s, tx,
            ay * ax * k + az * s, c + ay * ay * k, ay * az * k - ax * s, ty,
            az * ax * k - ay * s, az * ay * k + ax * s, c + az * az * k, tz,
            0, 0, 0, 1 };
    }

    static double[] Apply(double[] m, double[] p)
    {
        var q = new double[p.Length];
        for (int i = 0; i < p.Length; i += 3)
            for (int r = 0; r < 3; r++)
                q[i + r] = m[4 * r] * p[i] + m[4 * r + 1] * p[i + 1] + m[4 * r + 2] * p[i + 2] + m[4 * r + 3];
        return q;
    }

    static double MaxDiff(double[] a, double[] b)
    {
        double d = 0;
        for (int i = 0; i < a.Length; i++) d = Math.Max(d, Math.Abs(a[i] - b[i]));
        return d;
    }

    static int Main()
    {
        Check(Posetween.Posetween.Version.Contains("."), "version");
        var a = new double[] { 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3 };
        var x = Pose(2.0, 0.6, 0, 0.8, 4, -5, 6);
        var b = Apply(x, a);
        var fit = Posetween.Posetween.FitRigid(a, b);
        Check(MaxDiff(fit.Matrix, x) < 1e-12 && fit.Rms < 1e-12 && !fit.Degenerate, "fit, double");
        var af = Array.ConvertAll(a, v => (float)v);
        var bf = Array.ConvertAll(b, v => (float)v);
        Check(MaxDiff(Posetween.Posetween.FitRigid(af, bf).Matrix, x) < 1e-5, "fit, float");
        var line = new double[] { 0, 0, 0, 1, 1, 1, 2, 2, 2 };
        Check(Posetween.Posetween.FitRigid(line, Array.ConvertAll(line, v => v + 1)).Degenerate, "collinear is degenerate");

        var id = Pose(0, 1, 0, 0, 0, 0, 0);
        Check(MaxDiff(Posetween.Posetween.Interpolate(id, x, 1, Motion.Screw), x) < 1e-12, "interpolate at 1");
        var half = Posetween.Posetween.Interpolate(id, x, 0.5, Motion.Screw);
        Check(MaxDiff(Apply(half, Apply(half, a)), b) < 1e-12, "half a screw twice");
        var mid = Posetween.Posetween.Interpolate(id, x, 0.5, Motion.Decoupled, new double[] { 0, 0, 0 });
        Check(Math.Abs(mid[3] - 2) < 1e-12 && Math.Abs(mid[7] + 2.5) < 1e-12, "decoupled: the pivot halfway");

        Check(MaxDiff(Posetween.Posetween.TweenVertices(a, b, 1.0), b) == 0, "tween at 1 is END exactly");
        Check(MaxDiff(Posetween.Posetween.TweenVertices(a, b, 0.0), a) == 0, "tween at 0 is START exactly");
        var ft = Posetween.Posetween.TweenVertices(af, bf, 1.0);
        Check(ft.Length == 12 && ft[5] == bf[5], "tween, float");

        Throws(() => Posetween.Posetween.TweenVertices(a, b, 1.5), Status.TOutOfRange, "t outside [0, 1]", "outside [0, 1]");
        var bent = (double[])b.Clone();
        bent[0] += 0.5;
        Throws(() => Posetween.Posetween.TweenVertices(a, bent, 0.5), Status.NotRigid, "not rigid", "not a rigid motion");
        var nan = (double[])b.Clone();
        nan[2] = double.NaN;
        Throws(() => Posetween.Posetween.FitRigid(a, nan), Status.NonFinite, "NaN");
        Throws(() => Posetween.Posetween.FitRigid(new double[0], new double[0]), Status.TooFewPoints, "no points");
        var scaled = (double[])x.Clone();
        scaled[0] *= 2;
        Throws(() => Posetween.Posetween.Interpolate(id, scaled, 0.5), Status.NotARigidMatrix, "not a rigid matrix");
        try { Posetween.Posetween.FitRigid(a, new double[9]); Check(false, "lengths differ"); }
        catch (ArgumentException) { Check(true, ""); }

        // The plan (what a C# script component calls): a pose at any t, the vertices, its errors.
        using (var plan = new Plan(new[] { a, b }, new[] { "--frames=5", "--ease=in-out" }))
        {
            Check(plan.Info.Frames == 5 && plan.Info.Bodies == 1 && plan.Info.Vertices == 4, "plan info");
            Check(MaxDiff(plan.PoseAt(4), x) < 1e-12, "plan pose at the last frame");
            Check(MaxDiff(plan.PositionsAt(4), b) == 0 && MaxDiff(plan.PositionsAt(0), a) == 0, "plan keys exact");
            var m = plan.PoseAt(2.5);
            Check(MaxDiff(Apply(m, a), plan.PositionsAt(2.5)) < 1e-12, "pose and positions agree between frames");
            Check(plan.Json.Contains("\"bodies\":1"), "plan json");
            Throws(() => plan.PoseAt(1, 3), Status.BadArgument, "body past the end", "body: 3 is past the 1 bodies");
        }
        Throws(() => new Plan(new[] { a, b }, new[] { "--interp=cubic" }), Status.Usage, "bad option", "--interp: 'cubic'");
        Throws(() => new Plan(new[] { a, bent }), Status.NotRigid, "plan of bent poses", "not a rigid motion");
        Throws(() => new Plan(new[] { a }), Status.Usage, "one pose", "at least 2 poses");
        var disposed = new Plan(new[] { a, b });
        disposed.Dispose();
        try { disposed.PoseAt(0); Check(false, "disposed plan"); }
        catch (ObjectDisposedException) { Check(true, ""); }
        Check(Native.pt_abi_version() == Posetween.Posetween.AbiVersion, "abi version");

        // The assignment's 100k-vertex solve through the binding.
        var rng = new Random(1);
        var big = new double[300000];
        for (int i = 0; i < big.Length; i++) big[i] = rng.NextDouble();
        var bigEnd = Apply(x, big);
        var watch = Stopwatch.StartNew();
        var moved = Posetween.Posetween.TweenVertices(big, bigEnd, 0.25);
        watch.Stop();
        Check(moved.Length == big.Length, "100k vertices");
        Console.WriteLine("100k-vertex solve: " + watch.Elapsed.TotalMilliseconds.ToString("F1") + " ms");

        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }
}
