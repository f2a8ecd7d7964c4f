// posetween for C#: P/Invoke over the C ABI (libposetween_c, include/posetween_c.h).
// For Unity native plugins, Grasshopper C# components and any .NET or Mono program.
//
// Arrays are passed pinned, not copied (blittable double[] and float[] are
// pinned by the marshaller for the call). Matrices are 16 doubles, row-major:
// RhinoCommon's Transform M00..M33 and Unity's Matrix4x4 rows, in that order.
// Every failure throws PosetweenException with the status and its message.
using System;
using System.Runtime.InteropServices;
using System.Text;

namespace Posetween
{
    /// <summary>The status codes of the C ABI (posetween_c.h).</summary>
    public enum Status
    {
        Ok = 0, NullPointer = 1, TooFewPoints = 2, NonFinite = 3, Degenerate = 4, NotRigid = 5,
        TOutOfRange = 6, BadMotion = 7, NotARigidMatrix = 8, BadTolerance = 9, Internal = 10,
        Usage = 11, Input = 12, Output = 13, Interrupted = 14, BadArgument = 15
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
        [DllImport(Lib)] public static extern uint pt_abi_version();
        [DllImport(Lib)] public static extern int pt_plan_from_poses(IntPtr[] poses, UIntPtr[] counts, UIntPtr k, long[] labels,
                                                                     IntPtr[] names, IntPtr[] options, UIntPtr optionCount, out IntPtr plan);
        [DllImport(Lib)] public static extern int pt_plan_get_info(IntPtr plan, out PlanInfo info);
        [DllImport(Lib)] public static extern int pt_plan_positions(IntPtr plan, double t, [Out] double[] xyz);
        [DllImport(Lib)] public static extern int pt_plan_body_pose(IntPtr plan, UIntPtr body, double t, [Out] double[] matrix);
        [DllImport(Lib)] public static extern IntPtr pt_plan_json(IntPtr plan);
        [DllImport(Lib)] public static extern void pt_plan_free(IntPtr plan);
    }

    /// <summary>pt_plan_info: the plan's sizes and figures.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct PlanInfo
    {
        public ulong Vertices, Bodies, Parts, Keys;
        public long Frames;
        public double Rms, Tolerance;
    }

    /// <summary>The motion through K poses of one mesh (tween_cli's plan), asked at any frame time:
    /// each body's 4x4 pose (a Transform for any geometry) or every vertex. Dispose it (or let it be collected).</summary>
    public sealed class Plan : IDisposable
    {
        IntPtr handle;
        public PlanInfo Info { get; }

        /// <summary>poses: K >= 2 arrays of xyz triples, the same vertices in the same order (START first).
        /// options: tween_cli's motion options as text, e.g. "--frames=48", "--interp=smooth", "--ease=in-out"
        /// (--frames defaults to 2). labels: one integer per vertex, each label a rigid part (null: one part).</summary>
        public Plan(double[][] poses, string[] options = null, long[] labels = null, string[] names = null)
        {
            Posetween.CheckAbi();
            if (poses == null) throw new ArgumentNullException(nameof(poses));
            var pins = new GCHandle[poses.Length];
            var texts = new Utf8Strings(options ?? new string[0]);
            var poseNames = names == null ? null : new Utf8Strings(names);
            try
            {
                var pointers = new IntPtr[Math.Max(1, poses.Length)];
                var counts = new UIntPtr[Math.Max(1, poses.Length)];
                for (int i = 0; i < poses.Length; i++)
                {
                    if (poses[i] == null) throw new ArgumentNullException("poses[" + i + "]");
                    if (poses[i].Length % 3 != 0) throw new ArgumentException("poses[" + i + "]: length " + poses[i].Length + " is not a multiple of 3");
                    pins[i] = GCHandle.Alloc(poses[i], GCHandleType.Pinned);  // read in place, not copied
                    pointers[i] = pins[i].AddrOfPinnedObject();
                    counts[i] = (UIntPtr)(poses[i].Length / 3);
                }
                Posetween.Check(Native.pt_plan_from_poses(pointers, counts, (UIntPtr)poses.Length, labels,
                                                          poseNames?.Pointers, texts.Pointers, (UIntPtr)texts.Count, out handle));
            }
            finally
            {
                foreach (var p in pins) if (p.IsAllocated) p.Free();
                texts.Dispose();
                poseNames?.Dispose();
            }
            Posetween.Check(Native.pt_plan_get_info(handle, out PlanInfo info));
            Info = info;
        }

        /// <summary>Body `body`'s motion at frame time t (0 to Frames - 1, whole or not): START's coordinates to the world,
        /// 16 numbers row-major (RhinoCommon's Transform M00..M33).</summary>
        public double[] PoseAt(double t, int body = 0)
        {
            if (body < 0) throw new ArgumentOutOfRangeException(nameof(body));
            var m = new double[16];
            Posetween.Check(Native.pt_plan_body_pose(Live(), (UIntPtr)body, t, m));
            return m;
        }

        /// <summary>Every vertex at frame time t, xyz triples; a key's frame gives its own vertices exactly.</summary>
        public double[] PositionsAt(double t)
        {
            var xyz = new double[3 * (int)Info.Vertices];
            Posetween.Check(Native.pt_plan_positions(Live(), t, xyz));
            return xyz;
        }

        /// <summary>The plan's report as JSON: warnings, part names, bodies, the rms of every part at every key.</summary>
        public string Json => Posetween.Utf8(Native.pt_plan_json(Live()));

        IntPtr Live()
        {
            if (handle == IntPtr.Zero) throw new ObjectDisposedException(nameof(Plan));
            return handle;
        }

        public void Dispose()
        {
            if (handle != IntPtr.Zero) Native.pt_plan_free(handle);
            handle = IntPtr.Zero;
            GC.SuppressFinalize(this);
        }

        ~Plan() { if (handle != IntPtr.Zero) Native.pt_plan_free(handle); }
    }

    /// <summary>Strings as NUL-terminated UTF-8 in unmanaged memory, for const char* const* arguments.</summary>
    sealed class Utf8Strings : IDisposable
    {
        public readonly IntPtr[] Pointers;
        public int Count { get; }
        public Utf8Strings(string[] values)
        {
            Count = values.Length;
            Pointers = new IntPtr[Math.Max(1, values.Length)];
            for (int i = 0; i < values.Length; i++)
            {
                var bytes = Encoding.UTF8.GetBytes((values[i] ?? throw new ArgumentNullException("options[" + i + "]")) + "\0");
                Pointers[i] = Marshal.AllocHGlobal(bytes.Length);
                Marshal.Copy(bytes, 0, Pointers[i], bytes.Length);
            }
        }
        public void Dispose()
        {
            for (int i = 0; i < Count; i++) if (Pointers[i] != IntPtr.Zero) Marshal.FreeHGlobal(Pointers[i]);
        }
    }

    public static class Posetween
    {
        /// <summary>The C ABI version this binding was written for (PT_ABI_VERSION).</summary>
        public const uint AbiVersion = 2;

        /// <summary>The library's version, "major.minor.patch".</summary>
        public static string Version => Utf8(Native.pt_version());

        /// <summary>The message of a status code.</summary>
        public static string Message(Status s) => Utf8(Native.pt_status_string((int)s));

        /// <summary>Throws when the loaded library has another ABI than this binding (a clear error, never a crash later).</summary>
        public static void CheckAbi()
        {
            uint found = Native.pt_abi_version();
            if (found != AbiVersion)
                throw new PosetweenException(Status.Internal, "posetween_c has ABI version " + found + ", this binding needs " + AbiVersion);
        }

        /// <summary>A NUL-terminated UTF-8 string of the library (paths and names may be any Unicode).</summary>
        internal static string Utf8(IntPtr p)
        {
            if (p == IntPtr.Zero) return "";
            int n = 0;
            while (Marshal.ReadByte(p, n) != 0) n++;
            var bytes = new byte[n];
            Marshal.Copy(p, bytes, 0, n);
            return Encoding.UTF8.GetString(bytes);
        }

        internal static void Check(int status, bool allowDegenerate = false)
        {
            if (status == 0 || (allowDegenerate && status == (int)Status.Degenerate)) return;
            string detail = Utf8(Native.pt_last_error());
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
