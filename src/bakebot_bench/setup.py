"""Packaging of bakebot_bench (ament_python)."""
from setuptools import find_packages, setup

package_name = 'bakebot_bench'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='BakeBot-AKG developers',
    maintainer_email='dev@bakebot-akg.invalid',
    description=open('package.xml').read().split('<description>')[1].split('</description>')[0],
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'bakebot-chaos = bakebot_bench.chaos:main',
            'bakebot-executive-coverage = bakebot_bench.executive_coverage:main',
            'bakebot-executive-faults = bakebot_bench.executive_faults:main',
            'bakebot-executive-journal = bakebot_bench.executive_journal:main',
        ],
    },
)
