"""Packaging of bakebot_web (ament_python)."""
from glob import glob

from setuptools import find_packages, setup

package_name = 'bakebot_web'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
    ],
    package_data={package_name: ['static/*']},
    include_package_data=True,
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='BakeBot-AKG developers',
    maintainer_email='dev@bakebot-akg.invalid',
    description=open('package.xml').read().split('<description>')[1].split('</description>')[0],
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'bakebot-web = bakebot_web.server:main',
            'bakebot-web-bench = bakebot_web.bench:main',
        ],
    },
)
