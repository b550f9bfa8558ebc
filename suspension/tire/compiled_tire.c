/* The tire's force law on the swing arm, compiled: the same arithmetic as tire.py's
 * _scalar_law and TireForce.user_function, in the same order, so results are bit-identical
 * (tests/unit/test_compiled_tire.py holds them equal). The solver calls it a few times a
 * step; in Python each call cost ~20k instructions, a quarter of a Leyni run. Built by
 * setup.py when a C compiler is there; without one tire.py uses its Python law. The road
 * tables are borrowed from tire.py's per-road cache (read-only numpy arrays), not copied.
 *
 * -ffp-contract=off (setup.py): no fused multiply-add, which would round differently
 * from Python's separate multiply and add. gcc may merge cos and sin of one angle into
 * one sincos call; glibc's gives the same bits as its cos and sin (the tests check it).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <structmember.h>
#include <math.h>
#include <string.h>

/* sha256 (16 hex digits) of this file, passed by setup.py: tire.py compares it with the
 * source beside the build and ignores a stale one. */
#ifndef SOURCE_DIGEST
#define SOURCE_DIGEST "unknown"
#endif

/* The law's constants, in the order TireForce.user_function (tire.py) passes them. */
enum {
    C_X_LO, C_INV_DX, C_R0, C_K, C_C, C_SPEED, C_X_REF, C_X_START, C_FZ0, C_KX_LOAD_MAX, C_V_MIN,
    C_PCX1, C_PDX1, C_PKX1, C_PKX2, C_PKX3, C_PEX1, C_ARM_X0, C_ARM_Y0, C_AXLE_X, C_AXLE_Y, N_CONSTANTS
};

typedef struct {
    PyObject_HEAD
    Py_buffer vw, vs;   /* the road tables, borrowed (read-only float64 arrays, cached per road) */
    const double *w, *s;      /* effective road height [m] and slope [-] on a uniform grid */
    Py_ssize_t n;
    double c[N_CONSTANTS];
    char moving, slip_on;   /* switched by the simulation after statics, as TireForce's */
} ArmTire;

/* A 1-d C-contiguous float64 buffer of at least two points (a numpy array). */
static int get_table(PyObject *obj, Py_buffer *view, const char *what)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return -1;
    if (view->ndim != 1 || view->itemsize != (Py_ssize_t)sizeof(double) || view->format == NULL
        || strcmp(view->format, "d") != 0 || view->shape[0] < 2) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: a 1-d float64 array of at least two points wanted", what);
        return -1;
    }
    return 0;
}

static int ArmTire_init(ArmTire *self, PyObject *args, PyObject *kwds)
{
    PyObject *w, *s, *constants;
    static char *kwlist[] = {"w", "s", "constants", NULL};
    if (self->w != NULL) {
        PyErr_SetString(PyExc_TypeError, "compiled tire: already initialised");
        return -1;
    }
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "OOO", kwlist, &w, &s, &constants)) return -1;
    PyObject *fast = PySequence_Fast(constants, "compiled tire: constants must be a sequence");
    if (fast == NULL) return -1;
    if (PySequence_Fast_GET_SIZE(fast) != N_CONSTANTS) {
        PyErr_Format(PyExc_ValueError, "compiled tire: %zd constants, %d wanted", PySequence_Fast_GET_SIZE(fast),
                     (int)N_CONSTANTS);
        Py_DECREF(fast);
        return -1;
    }
    for (int i = 0; i < N_CONSTANTS; i++) {
        self->c[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(fast, i));
        if (self->c[i] == -1.0 && PyErr_Occurred()) {
            Py_DECREF(fast);
            return -1;
        }
    }
    Py_DECREF(fast);
    if (get_table(w, &self->vw, "compiled tire: road height table") < 0) return -1;
    if (get_table(s, &self->vs, "compiled tire: road slope table") < 0) {
        PyBuffer_Release(&self->vw);
        return -1;
    }
    if (self->vw.shape[0] != self->vs.shape[0]) {
        PyBuffer_Release(&self->vw);
        PyBuffer_Release(&self->vs);
        PyErr_SetString(PyExc_ValueError, "compiled tire: height and slope tables differ in length");
        return -1;
    }
    self->w = self->vw.buf;
    self->s = self->vs.buf;
    self->n = self->vw.shape[0];
    return 0;
}

static void ArmTire_dealloc(ArmTire *self)
{
    if (self->w != NULL) {
        PyBuffer_Release(&self->vw);
        PyBuffer_Release(&self->vs);
    }
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int ready(const ArmTire *T)
{
    if (T->w == NULL) {
        PyErr_SetString(PyExc_TypeError, "compiled tire: not initialised");
        return 0;
    }
    return 1;
}

/* tire.py's _scalar_law: out = (Fx, Fy, Mz, Fn, rho). Returns -1 with an exception set
 * where Python's int() would raise (a NaN or infinite road position). */
static int law(const ArmTire *T, double t, double x, double y, double vx, double vy, double wz, double out[5])
{
    const double *c = T->c;
    double X, Xdot;
    if (T->moving) {
        X = c[C_X_START] + c[C_SPEED] * t + (x - c[C_X_REF]);
        Xdot = c[C_SPEED] + vx;
    } else {
        X = c[C_X_START] + (x - c[C_X_REF]);
        Xdot = vx;
    }
    double f = (X - c[C_X_LO]) * c[C_INV_DX];
    if (!isfinite(f)) {
        PyErr_SetString(PyExc_ValueError, "compiled tire: road position is not finite");
        return -1;
    }
    double w, s, dw, ds;
    Py_ssize_t last = T->n - 1;
    if (f <= -1.0) {  /* int(f) < 0 (int() truncates towards zero) */
        w = T->w[0]; s = T->s[0]; dw = 0.0; ds = 0.0;
    } else if (f >= (double)last) {
        w = T->w[last]; s = T->s[last]; dw = 0.0; ds = 0.0;
    } else {
        Py_ssize_t i = (Py_ssize_t)f;
        f -= (double)i;
        double w0 = T->w[i], s0 = T->s[i];
        dw = T->w[i + 1] - w0;
        ds = T->s[i + 1] - s0;
        w = w0 + f * dw;
        s = s0 + f * ds;
        dw = dw * c[C_INV_DX];
        ds = ds * c[C_INV_DX];
    }
    double cos_b = 1.0 / sqrt(1.0 + s * s);
    double h = y - w;
    double rho = c[C_R0] - h * cos_b;
    memset(out, 0, 5 * sizeof(double));
    out[4] = rho;
    if (rho <= 0.0) return 0;
    double rho_dot = (-(vy - dw * Xdot) + h * s * cos_b * cos_b * ds * Xdot) * cos_b;
    double fn = c[C_K] * rho + c[C_C] * rho_dot;
    if (fn <= 0.0) return 0;
    double fx = 0.0;
    if (T->slip_on) {
        double re = c[C_R0] - rho / 3.0;
        double a_x = Xdot < 0.0 ? -Xdot : Xdot;
        double kappa = (-wz * re - Xdot) / (a_x > c[C_V_MIN] ? a_x : c[C_V_MIN]);
        double d = c[C_PDX1] * fn;
        double fz_k = fn < c[C_KX_LOAD_MAX] ? fn : c[C_KX_LOAD_MAX];
        double dfz = (fz_k - c[C_FZ0]) / c[C_FZ0];
        double bk = fz_k * (c[C_PKX1] + c[C_PKX2] * dfz) * exp(c[C_PKX3] * dfz) / (c[C_PCX1] * d) * kappa;
        fx = d * sin(c[C_PCX1] * atan(bk - c[C_PEX1] * (bk - atan(bk))));
    }
    out[0] = (-s * fn + fx) * cos_b;
    out[1] = (fn + s * fx) * cos_b;
    out[2] = fx * (c[C_R0] - rho);
    out[3] = fn;
    return 0;
}

static int read4(PyObject *seq, double v[4], const char *what)
{
    PyObject *fast = PySequence_Fast(seq, what);
    if (fast == NULL) return -1;
    if (PySequence_Fast_GET_SIZE(fast) < 4) {
        Py_DECREF(fast);
        PyErr_Format(PyExc_ValueError, "%s: 4 coordinates wanted (arm x, y, phi; spin)", what);
        return -1;
    }
    for (int i = 0; i < 4; i++) {
        v[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(fast, i));
        if (v[i] == -1.0 && PyErr_Occurred()) {
            Py_DECREF(fast);
            return -1;
        }
    }
    Py_DECREF(fast);
    return 0;
}

/* The ObjectGenericODE2 force user function (mbs, t, itemNumber, q, q_t) -> [Fx, Fy, M, Mz]. */
static PyObject *ArmTire_call(ArmTire *self, PyObject *args, PyObject *kwds)
{
    PyObject *mbs, *item, *oq, *oqt;
    double t, q[4], qt[4], out[5];
    if (kwds != NULL && PyDict_GET_SIZE(kwds) != 0) {
        PyErr_SetString(PyExc_TypeError, "compiled tire: positional arguments only");
        return NULL;
    }
    if (!ready(self) || !PyArg_ParseTuple(args, "OdOOO", &mbs, &t, &item, &oq, &oqt)) return NULL;
    if (read4(oq, q, "compiled tire: q") < 0 || read4(oqt, qt, "compiled tire: q_t") < 0) return NULL;
    const double *c = self->c;
    double cq = cos(q[2]), sq = sin(q[2]), w = qt[2];
    double bx = cq * c[C_AXLE_X] - sq * c[C_AXLE_Y], by = sq * c[C_AXLE_X] + cq * c[C_AXLE_Y];
    if (law(self, t, c[C_ARM_X0] + q[0] + bx, c[C_ARM_Y0] + q[1] + by, qt[0] - w * by, qt[1] + w * bx, qt[3], out) < 0)
        return NULL;
    return Py_BuildValue("[dddd]", out[0], out[1], bx * out[1] - by * out[0], out[2]);
}

static PyObject *ArmTire_law(ArmTire *self, PyObject *args)
{
    double t, x, y, vx, vy, wz, out[5];
    if (!ready(self) || !PyArg_ParseTuple(args, "dddddd", &t, &x, &y, &vx, &vy, &wz)) return NULL;
    if (law(self, t, x, y, vx, vy, wz, out) < 0) return NULL;
    return Py_BuildValue("(ddddd)", out[0], out[1], out[2], out[3], out[4]);
}

static PyMethodDef ArmTire_methods[] = {
    {"law", (PyCFunction)ArmTire_law, METH_VARARGS,
     "law(t, x, y, vx, vy, wz) -> (Fx, Fy, Mz, Fn, rho): the wheel-centre law, as TireForce.force."},
    {NULL, NULL, 0, NULL}
};

static PyMemberDef ArmTire_members[] = {
    {"moving", T_BOOL, offsetof(ArmTire, moving), 0, "the road moves under the wheel at the bench speed"},
    {"slip_on", T_BOOL, offsetof(ArmTire, slip_on), 0, "the Magic Formula slip force is on"},
    {NULL, 0, 0, 0, NULL}
};

static PyTypeObject ArmTireType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "suspension.tire.compiled_tire.ArmTire",
    .tp_doc = "ArmTire(w, s, constants): the tire's force on the swing arm and the wheel's spin, compiled.",
    .tp_basicsize = sizeof(ArmTire),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)ArmTire_init,
    .tp_dealloc = (destructor)ArmTire_dealloc,
    .tp_call = (ternaryfunc)ArmTire_call,
    .tp_methods = ArmTire_methods,
    .tp_members = ArmTire_members,
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "compiled_tire",
    "The tire's force law compiled (tire.py's law, bit-identical).", -1, NULL, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit_compiled_tire(void)
{
    if (PyType_Ready(&ArmTireType) < 0) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    Py_INCREF(&ArmTireType);
    if (PyModule_AddObject(m, "ArmTire", (PyObject *)&ArmTireType) < 0) {
        Py_DECREF(&ArmTireType);
        Py_DECREF(m);
        return NULL;
    }
    if (PyModule_AddStringConstant(m, "SOURCE_DIGEST", SOURCE_DIGEST) < 0
        || PyModule_AddIntConstant(m, "N_CONSTANTS", N_CONSTANTS) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
