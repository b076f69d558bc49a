"""Build hook: ship the top-level ``configs/`` folder inside the wheel as ``physics._configs``.

Everything else about the distribution is declared in ``pyproject.toml``. The default configs are
kept at the top of the repository (where users look for them) and are also installed as package
data, so ``pip install .`` followed by ``gymnasium.make(...)`` works outside a checkout.
"""

from setuptools import find_namespace_packages, find_packages, setup

code_packages = find_packages(include=["physics", "physics.*", "ship_env", "ship_env.*",
                                       "agents", "agents.*", "shipsim", "shipsim.*"])
# configs/__init__.py makes physics._configs a regular package in the wheel (its sub-folders are
# data folders, listed as namespace packages so that their YAML files are included)
config_packages = ["physics._configs"] + [
    "physics._configs." + p for p in find_namespace_packages(where="configs")
]
package_dir = {"physics._configs": "configs"}
package_dir.update({"physics._configs." + p: "configs/" + p.replace(".", "/")
                    for p in find_namespace_packages(where="configs")})

setup(
    packages=code_packages + config_packages,
    package_dir=package_dir,
    package_data={"physics": ["data/*/*.nc", "data/*/*.npz"],
                  "agents": ["policies/*/*.pt", "policies/*/*.npz", "policies/*/*.yaml",
                             "policies/*/*.json", "policies/*/*.md"],
                  **{p: ["*.yaml", "*.md", "*.stl"] for p in config_packages}},
)
