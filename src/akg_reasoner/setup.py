"""Packaging of akg_reasoner (ament_python)."""
from glob import glob

from setuptools import find_packages, setup

package_name = 'akg_reasoner'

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
            'akg_reasoner = akg_reasoner.node:main',
            'akg-resolve = akg_reasoner.cli:main',
            'akg-coverage = akg_reasoner.coverage:main',
            'akg-eval = akg_reasoner.evaluate:main',
            'akg-eval-precision = akg_reasoner.precision:main',
            'akg-bench = akg_reasoner.bench:main',
            'akg-paper-tables = akg_reasoner.paper_tables:main',
            'akg-ask = akg_reasoner.ask:main',
        ],
    },
)
