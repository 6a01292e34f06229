"""Packaging of bakebot_bringup (ament_python)."""
from glob import glob

from setuptools import find_packages, setup

package_name = 'bakebot_bringup'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
        ('share/' + package_name + '/config', glob('config/*.yaml') + glob('config/*.rviz') + glob('config/*.json')),
        ('share/' + package_name + '/recipes', glob('recipes/*.txt')),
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
            'bakebot-up = bakebot_bringup.up:main',
            'bakebot-record = bakebot_bringup.recorder:main',
            'bakebot-demo = bakebot_bringup.demo:main',
            'bakebot-bag-info = bakebot_bringup.bag_tools:info_main',
            'bakebot-bag-reindex = bakebot_bringup.bag_tools:reindex_main',
            'bakebot-shutdown-bench = bakebot_bringup.shutdown_bench:main',
        ],
    },
)
