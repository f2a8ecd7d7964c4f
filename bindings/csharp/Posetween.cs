// posetween for C#: P/Invoke over the C ABI (libposetween_c, include/posetween_c.h).
// For Unity native plugins, Grasshopper C# components and any .NET or Mono program.
//
// Arrays are passed pinned, not copied (blittable double[] and float[] are
// pinned by the marshaller for the call). Matrices are 16 doubles, row-major:
// RhinoCommon's Transform M00..M33 and Unity's Matrix4x4 rows, in that order.
// Every failure throws PosetweenException with the status and its message.
using System;
using System.Runtime.InteropServices;

namespace Posetween
{
    /// <summary>The status codes of the C ABI (posetween_c.h).</summary>
    public enum Status
    {
        Ok = 0, NullPointer = 1, TooFewPoints = 2, NonFinite = 3, Degenerate = 4, NotRigid = 5,
        TOutOfRange = 6, BadMotion = 7, NotARigidMatrix = 8, BadTolerance = 9, Internal = 10
    }

    /// <summary>decoupled: the rotation slerped about a pivot that moves straight; screw: the SE(3) geodesic.</summary>
    public enum Motion { Decoupled = 0, Screw = 1 }

    /// <summary>A failure of a posetween call: its status and the detailed message.</summary>
    public class PosetweenException : Exception
    {
        public Status Status { get; }
        public PosetweenException(Status status, string message) : base(message) { Status = status; }
    }

    /// <summary>The result of a fit: the row-major 4x4 matrix, the rms and largest residual.</summary>
    public struct Fit
    {
        public double[] Matrix;
        public double Rms;
        public double MaxError;
        /// <summary>True when the points are collinear (the roll is undetermined; the smallest rotation was used).</summary>
        public bool Degenerate;
    }

    public static class Native
    {
        const string Lib = "posetween_c";

        [DllImport(Lib)] public static extern int pt_fit_rigid_d(double[] from, double[] to, UIntPtr count, [Out] double[] matrix, out double rms, out double maxError);
        [DllImport(Lib)] public static extern int pt_fit_rigid_f(float[] from, float[] to, UIntPtr count, [Out] double[] matrix, out double rms, out double maxError);
        [DllImport(Lib)] public static extern int pt_interpolate(double[] a, double[] b, double t, int motion, double[] pivot, [Out] double[] matrix);
        [DllImport(Lib)] public static extern int pt_tween_vertices_d(double[] start, double[] end, UIntPtr count, double t, double tolerance, [Out] double[] output);
        [DllImport(Lib)] public static extern int pt_tween_vertices_f(float[] start, float[] end, UIntPtr count, double t, double tolerance, [Out] float[] output);
        [DllImport(Lib)] public static extern IntPtr pt_status_string(int status);
        [DllImport(Lib)] public static extern IntPtr pt_last_error();
        [DllImport(Lib)] public static extern IntPtr pt_version();
    }

    public static class Posetween
    {
        /// <summary>The library's version, "major.minor.patch".</summary>
        public static string Version => Marshal.PtrToStringAnsi(Native.pt_version());

        /// <summary>The message of a status code.</summary>
        public static string Message(Status s) => Marshal.PtrToStringAnsi(Native.pt_status_string((int)s));

        static void Check(int status, bool allowDegenerate = false)
        {
            if (status == 0 || (allowDegenerate && status == (int)Status.Degenerate)) return;
            string detail = Marshal.PtrToStringAnsi(Native.pt_last_error());
            throw new PosetweenException((Status)status, string.IsNullOrEmpty(detail) ? Message((Status)status) : detail);
        }

        static UIntPtr Points(Array a, string name, int floatsPerPoint = 3)
        {
            if (a == null) throw new ArgumentNullException(name);
            if (a.Length % floatsPerPoint != 0) throw new ArgumentException(name + ": length " + a.Length + " is not a multiple of 3 (x, y, z per point)");
            return (UIntPtr)(a.Length / floatsPerPoint);
        }

        static void SameLength(Array a, Array b)
        {
            if (b != null && a != null && a.Length != b.Length)
                throw new ArgumentException("the two point arrays differ in length (" + a.Length + " and " + b.Length + ")");
        }

        delegate int FitCall(double[] matrix, out double rms, out double maxError);

        static Fit FitWith(Array from, Array to, FitCall call)
        {
            SameLength(from, to);
            Points(from, "from");
            var m = new double[16];
            int s = call(m, out double rms, out double max);
            Check(s, allowDegenerate: true);
            return new Fit { Matrix = m, Rms = rms, MaxError = max, Degenerate = s == (int)Status.Degenerate };
        }

        /// <summary>The rigid transform that best maps `from` onto `to` (xyz triples), least squares over all points.</summary>
        public static Fit FitRigid(double[] from, double[] to) =>
            FitWith(from, to, (double[] m, out double rms, out double max) =>
                Native.pt_fit_rigid_d(from, to, Points(from, "from"), m, out rms, out max));

        /// <summary>The same for float coordinates, as RhinoCommon's Mesh.Vertices.ToFloatArray() gives them.</summary>
        public static Fit FitRigid(float[] from, float[] to) =>
            FitWith(from, to, (double[] m, out double rms, out double max) =>
                Native.pt_fit_rigid_f(from, to, Points(from, "from"), m, out rms, out max));

        /// <summary>The pose between a (t = 0) and b (t = 1), row-major 4x4 matrices.</summary>
        public static double[] Interpolate(double[] a, double[] b, double t, Motion motion = Motion.Decoupled, double[] pivot = null)
        {
            if (a == null || a.Length != 16) throw new ArgumentException("a: 16 numbers, row-major");
            if (b == null || b.Length != 16) throw new ArgumentException("b: 16 numbers, row-major");
            if (pivot != null && pivot.Length != 3) throw new ArgumentException("pivot: 3 numbers");
            var m = new double[16];
            Check(Native.pt_interpolate(a, b, t, (int)motion, pivot, m));
            return m;
        }

        /// <summary>The assignment's component: START's vertices moved to t in [0, 1], as tween_cli moves them.
        /// tolerance: the largest rms of the fit, relative to START's bounding-box diagonal.</summary>
        public static double[] TweenVertices(double[] start, double[] end, double t, double tolerance = 1e-4)
        {
            SameLength(start, end);
            var output = new double[start?.Length ?? 0];
            Check(Native.pt_tween_vertices_d(start, end, Points(start, "start"), t, tolerance, output));
            return output;
        }

        /// <summary>The same for float coordinates (Mesh.Vertices.ToFloatArray()).</summary>
        public static float[] TweenVertices(float[] start, float[] end, double t, double tolerance = 1e-4)
        {
            SameLength(start, end);
            var output = new float[start?.Length ?? 0];
            Check(Native.pt_tween_vertices_f(start, end, Points(start, "start"), t, tolerance, output));
            return output;
        }
    }
}
