"""Packaging of bakebot_executive (ament_python)."""
from glob import glob

from setuptools import find_packages, setup

package_name = 'bakebot_executive'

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
            'bakebot_executive = bakebot_executive.node:main',
            'bakebot-plan = bakebot_executive.cli:plan_main',
            'bakebot-plan-train = bakebot_executive.cli:train_main',
            'bakebot-plan-eval = bakebot_executive.cli:eval_main',
            'bakebot-plan-annotate = bakebot_executive.annotate:main',
        ],
    },
)
