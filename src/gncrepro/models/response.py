"""Frequency responses of modal models by the closed form (batched over plants and frequencies).

The modal form of the seed's Eq. 1 has, per mode, the transfer function
``(c_q + c_qd s) b / (s^2 + 2 zeta omega s + omega^2)``; summed over the modes this gives any
input-output pair's response without a state-space solve, for many plants (perturbed
frequencies) at once.
"""

from __future__ import annotations

import numpy as np

__all__ = ["modal_responses", "modal_plant_responses"]


def modal_responses(omega_n, zeta, b, c_q, c_qd, omega) -> np.ndarray:
    """Transfer functions of a modal model by the closed form, batched over plants and frequencies.

    ``g(s) = sum_i (c_q,i + c_qd,i s) b_i / (s^2 + 2 zeta_i omega_i s + omega_i^2)`` at
    ``s = j omega``.

    Parameters
    ----------
    omega_n, zeta : array_like, shape (..., modes)
        Natural frequencies and damping ratios (leading axes: e.g. perturbed plants).
    b : array_like, shape (modes, inputs)
        Input coefficients (``b_u`` or ``b_w`` of a :class:`~gncrepro.models.modal.ModalModel`).
    c_q, c_qd : array_like, shape (outputs, modes)
        Output coefficients (``c_zq``/``c_zqd`` or ``c_yq``/``c_yqd``).
    omega : array_like, shape (nw,)
        Frequencies (rad/s).

    Returns
    -------
    ndarray of complex, shape (..., nw, outputs, inputs)

    See Also
    --------
    gncrepro.lq.lqg.plant_responses : The four SISO responses by a state-space solve.
    control.StateSpace.frequency_response : python-control's, one plant at a time.

    References
    ----------
    Campbell & Crawley, Eqs. 1-2 (each entry of Eq. 2 is such a sum).

    Examples
    --------
    Two plants (the second with perturbed frequencies), one mode each:

    >>> import numpy as np
    >>> w = np.array([0.5, 2.0])
    >>> g = modal_responses([[2.0], [2.2]], [[0.05], [0.05]], [[3.0]], [[1.0]], [[0.5]], w)
    >>> g.shape
    (2, 2, 1, 1)
    >>> s = 1j * w
    >>> bool(np.allclose(g[1, :, 0, 0], (1.0 + 0.5 * s) * 3.0 / (s**2 + 0.22 * s + 2.2**2)))
    True
    """
    s = 1j * np.asarray(omega, dtype=float)[:, None]  # (nw, 1)
    wn = np.asarray(omega_n, dtype=float)[..., None, :]  # (..., 1, modes)
    zn = np.asarray(zeta, dtype=float)[..., None, :]
    h = 1.0 / (s**2 + 2 * zn * wn * s + wn**2)  # (..., nw, modes)
    b = np.asarray(b, dtype=float)  # double precision whatever its dtype (longdouble: complex256)
    num_q = np.einsum("...wi,oi,ij->...woj", h, np.asarray(c_q, dtype=float), b)
    num_d = np.einsum("...wi,oi,ij->...woj", h, np.asarray(c_qd, dtype=float), b)
    return num_q + s[..., None] * num_d


def modal_plant_responses(model, omega, omega_n=None) -> dict:
    """The four transfer functions of Campbell & Crawley's Eq. 30 for every actuator/sensor
    pair of a modal model, by :func:`modal_responses`, batched over plants and frequencies.

    Parameters
    ----------
    model : gncrepro.models.modal.ModalModel
        Its first disturbance input and first performance output are used.
    omega : array_like, shape (nw,)
        Frequencies (rad/s).
    omega_n : array_like, shape (..., modes), optional
        Natural frequencies of perturbed plants (damping and mode shapes as ``model``'s);
        default: the model's own (no leading axes).

    Returns
    -------
    dict of ndarray (complex)
        ``g_yu`` (..., nw, sensors, actuators), ``g_yw`` (..., nw, sensors), ``g_zu``
        (..., nw, actuators), ``g_zw`` (..., nw).

    See Also
    --------
    gncrepro.lq.lqg.plant_responses : One pair's four responses by a state-space solve.

    References
    ----------
    Campbell & Crawley, Eq. 30 (the closed loop from these four responses).

    Examples
    --------
    >>> import numpy as np
    >>> from gncrepro.models.modal import modal_model
    >>> m = modal_model([2.0], [0.05], [1.0], c_zqd=[1.0], c_yqd=[1.0])
    >>> g = modal_plant_responses(m, np.array([1.0, 2.0]))
    >>> g["g_yu"].shape, g["g_zw"].shape
    ((2, 1, 1), (2,))
    """
    if omega_n is None:
        modal = (model.omega, model.zeta)
    else:
        w = np.asarray(omega_n, dtype=float)
        modal = (w, np.broadcast_to(model.zeta, w.shape))
    y = (model.c_yq, model.c_yqd)
    z = (model.c_zq, model.c_zqd)
    return {
        "g_yu": modal_responses(*modal, model.b_u, *y, omega),
        "g_yw": modal_responses(*modal, model.b_w, *y, omega)[..., 0],
        "g_zu": modal_responses(*modal, model.b_u, *z, omega)[..., 0, :],
        "g_zw": modal_responses(*modal, model.b_w, *z, omega)[..., 0, 0],
    }
