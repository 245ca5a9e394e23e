"""ament_python package set-up for ship_sim_ros (works with colcon and with pip)."""

from pathlib import Path

from setuptools import find_packages, setup

package_name = "ship_sim_ros"


def config_files() -> list[tuple[str, list[str]]]:
    """Install config/** under share/ship_sim_ros/config, keeping the folder layout."""
    entries: dict[str, list[str]] = {}
    for path in sorted(Path("config").rglob("*")):
        if path.is_file():
            entries.setdefault(str(Path("share", package_name, path.parent)), []).append(str(path))
    return sorted(entries.items())


setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test", "test.*"]),
    package_data={"ship_sim_ros.analysis": ["data/*.csv"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        *config_files(),
    ],
    python_requires=">=3.10",
    # The nodes and the physics need only these; the analysis extra adds the campaign runner (dask, tqdm) and the
    # plots (matplotlib: ship-sim validate, the demo's time series); the bem extra the 3D panel method (Capytaine)
    # and its NetCDF databases (xarray, netCDF4). requirements.txt installs all three.
    install_requires=["numpy>=1.24", "scipy>=1.10", "pyyaml>=6.0", "mcap>=1.1", "zstandard>=0.20", "numba>=0.59"],
    extras_require={"analysis": ["dask>=2024.1", "distributed>=2024.1", "tqdm>=4.60", "matplotlib>=3.7"],
                    "bem": ["capytaine>=3.0,<4", "xarray>=2023.1", "netCDF4>=1.6", "tqdm>=4.60"],
                    "test": ["pytest>=7", "pytest-xdist>=3.5", "rosbags>=0.10", "shipmmg>=0.0.11"]},
    zip_safe=True,
    maintainer="ship_sim_ros developers",
    maintainer_email="ship-sim-ros@example.org",
    description="Ship motion in waves while manoeuvring (Koskinen 2012 unified model) as ROS 2 nodes.",
    license="Apache-2.0",
    tests_require=["pytest"],
    entry_points={
        "console_scripts": [
            "ship-sim = ship_sim_ros.cli:main",
            "recorder = ship_sim_ros.nodes.recorder:main",
            "player = ship_sim_ros.nodes.player:main",
            "simulator = ship_sim_ros.nodes.simulator:main",
            "autopilot = ship_sim_ros.nodes.autopilot:main",
            "foxglove_bridge = ship_sim_ros.nodes.foxglove_bridge:main",
        ],
    },
)
