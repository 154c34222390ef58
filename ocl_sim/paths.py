"""Where the shipped data folders live: a checkout or an installed wheel.

From a checkout (editable install or plain ``PYTHONPATH``) the folders are at the top of the
repository; a non-editable install carries copies in ``ocl_sim/_data/`` (see ``setup.py``).
"""

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent


def checkout_root() -> Path:
    """Return the folder above the package: the repository root in a checkout.

    Returns
    -------
    Path
        The parent folder of ``ocl_sim/`` (a checkout's root, or ``site-packages`` when installed).
    """
    return _PACKAGE_DIR.parent


def data_dir(name: str) -> Path:
    """Return the folder ``name`` (``scenarios``, ``schemas`` or ``templates``).

    Parameters
    ----------
    name
        One of the shipped folder names.

    Returns
    -------
    Path
        The checkout's folder when running from a checkout, else the installed copy.
    """
    checkout = _PACKAGE_DIR.parent / name
    if (_PACKAGE_DIR.parent / "pyproject.toml").is_file() and checkout.is_dir():
        return checkout
    return _PACKAGE_DIR / "_data" / name


def scenarios_dir() -> Path:
    """Return the shipped scenario library folder."""
    return data_dir("scenarios")


def schemas_dir() -> Path:
    """Return the folder of exported JSON Schemas."""
    return data_dir("schemas")


def templates_dir() -> Path:
    """Return the folder of Jinja2 templates."""
    return data_dir("templates")
