"""Packaging of pr2_sim_bridge (ament_python)."""
from glob import glob

from setuptools import find_packages, setup

package_name = 'pr2_sim_bridge'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
    ],
    package_data={package_name: ['data/*', 'data/**/*']},
    include_package_data=True,
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='BakeBot-AKG developers',
    maintainer_email='dev@bakebot-akg.invalid',
    description=open('package.xml').read().split('<description>')[1].split('</description>')[0],
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'pr2_sim_bridge = pr2_sim_bridge.node:main',
            'pr2-bench = pr2_sim_bridge.bench:main',
        ],
    },
)
