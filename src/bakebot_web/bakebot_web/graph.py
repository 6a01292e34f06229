"""The web view's ROS client: the graph through `BakebotCommander` plus the robot topics (the ROS shell).

Everything the page learns comes from the graph's public interfaces: /recipe/parse, /akg/resolve_action,
/bakebot/execute_recipe (goal, feedback, result), /bakebot/status, /bakebot/help_request, /bakebot/help_response,
/joint_states, /robot_description and, when configured, a sensor_msgs/Image camera topic.
"""
from __future__ import annotations

import threading
import time
import uuid
from dataclasses import dataclass

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import String

from bakebot_interfaces.srv import PlanRecipe, WorldState

from bakebot_web import convert, run_state
from bakebot_web.images import image_to_png
from bakebot_web.robot_meshes import MeshTable
from bakebot_web.robot_view import RobotModel
from bakebot_web.run_state import RunMeta

SERVICES = ('/recipe/parse', '/akg/resolve_action', '/bakebot/help_response')
ACTION = '/bakebot/execute_recipe'


@dataclass
class GraphSettings:
    """Time-outs and topics of the ROS client (parameters of the bakebot_web node)."""

    parse_timeout_s: float = 30.0
    resolve_timeout_s: float = 5.0
    goal_timeout_s: float = 10.0
    help_timeout_s: float = 5.0
    camera_topic: str = '/head_camera/rgb/image_raw'   # '' = none
    plan_service: str = '/bakebot/plan_recipe'
    plan_timeout_s: float = 30.0
    world_state_service: str = '/pr2/world_state'
    world_state_period_s: float = 1.0
    robot_period_s: float = 0.2
    camera_period_s: float = 0.5
    joint_states_stale_s: float = 2.0


class RosGraphBackend:
    """The backend of `WebApp`, over ROS. Thread-safe: called from the HTTP handler threads."""

    def __init__(self, commander, settings: GraphSettings) -> None:
        self.cmd = commander
        self.node = commander.node
        self.settings = settings
        self._lock = threading.Lock()
        self._calls = threading.Lock()
        self._run: RunMeta | None = None
        self._answers: dict[str, dict] = {}     # request_id -> answer given from the page (any run)
        self._model: RobotModel | None = None
        self._model_error = ''
        self._meshes: MeshTable | None = None
        self._joints: dict[str, float] = {}
        self._joints_wall = 0.0
        self._frame: dict | None = None
        self._frame_wall = 0.0
        self._image: Image | None = None
        self._png: bytes | None = None
        self._png_wall = 0.0
        self._image_error = ''
        self._conv: dict[int, tuple[object, dict]] = {}
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.node.create_subscription(String, '/robot_description', self._on_description, latched)
        self.node.create_subscription(JointState, '/joint_states', self._on_joints, qos_profile_sensor_data)
        self._viewers = 0
        self._camera_sub = None
        self._plan = self.node.create_client(PlanRecipe, settings.plan_service) if settings.plan_service else None
        self._world: dict | None = None
        self._world_wall = 0.0
        self._world_future = None
        self._world_client = None
        if settings.world_state_service and settings.world_state_period_s > 0:
            self._world_client = self.node.create_client(WorldState, settings.world_state_service)
            self.node.create_timer(settings.world_state_period_s, self._poll_world)

    # -- subscriptions ------------------------------------------------------------------------
    def _on_description(self, msg: String) -> None:
        try:
            model = RobotModel.from_urdf(msg.data)
            err = ''
        except ValueError as exc:
            model, err = None, str(exc)
            self.node.get_logger().error(f'/robot_description unusable: {exc}')
        meshes = MeshTable.from_urdf(msg.data) if model is not None else None
        if meshes is not None and meshes.missing:
            self.node.get_logger().warning(f'{len(meshes.missing)} meshes of /robot_description not found '
                                           f'(e.g. {meshes.missing[0]}): the 3D view draws without them')
        with self._lock:
            self._model, self._model_error, self._frame, self._meshes = model, err, None, meshes

    def _on_joints(self, msg: JointState) -> None:
        pos = dict(zip(msg.name, (float(p) for p in msg.position)))
        with self._lock:
            self._joints.update(pos)
            self._joints_wall = time.monotonic()

    def _on_image(self, msg: Image) -> None:
        with self._lock:
            self._image = msg

    def viewer_joined(self) -> None:
        """A page opened the event stream: subscribe to the camera (the bridge renders only for subscribers)."""
        with self._lock:
            self._viewers += 1
            if self._camera_sub is None and self.settings.camera_topic:
                self._camera_sub = self.node.create_subscription(Image, self.settings.camera_topic, self._on_image,
                                                                 qos_profile_sensor_data)

    def viewer_left(self) -> None:
        """A page closed its event stream: drop the camera subscription when nobody watches."""
        with self._lock:
            self._viewers = max(0, self._viewers - 1)
            if self._viewers == 0 and self._camera_sub is not None:
                self.node.destroy_subscription(self._camera_sub)
                self._camera_sub, self._image, self._png = None, None, None

    def _poll_world(self) -> None:
        """Timer: ask the bridge for the kitchen (non-blocking; the answer arrives in a done-callback)."""
        if self._world_future is not None and not self._world_future.done():
            return
        if not self._world_client.service_is_ready():
            return
        self._world_future = self._world_client.call_async(WorldState.Request())
        self._world_future.add_done_callback(self._on_world)

    def _on_world(self, future) -> None:
        try:
            resp = future.result()
        except Exception as exc:  # noqa: BLE001 - a failed call is shown, not raised
            self.node.get_logger().warn(f'world state call failed: {exc}')
            return
        if resp is None:
            return
        world = convert.to_plain(resp)
        world.pop('debug_json', None)  # debug only: the kitchen view reads the ObjectState list
        with self._lock:
            self._world, self._world_wall = world, time.monotonic()

    def world_state(self) -> dict | None:
        """The latest /pr2/world_state answer (objects, oven), with its age; None before the first."""
        with self._lock:
            if self._world is None:
                return None
            return dict(self._world, age_s=round(time.monotonic() - self._world_wall, 2))

    # -- status -------------------------------------------------------------------------------
    def graph_status(self) -> dict:
        """Which servers of the graph answer, and whether the robot topics arrive."""
        missing = self.cmd.wait_for_graph(timeout_s=0.0)
        with self._lock:
            age = time.monotonic() - self._joints_wall if self._joints_wall else None
            servers = {name: name not in missing for name in SERVICES + (ACTION,)}
            if self._plan is not None:
                servers[self.settings.plan_service] = self._plan.service_is_ready()
            if self._world_client is not None:
                servers[self.settings.world_state_service] = self._world_client.service_is_ready()
            return {
                'servers': servers,
                'ready': not missing,
                'robot_description': self._model is not None,
                'robot_description_error': self._model_error,
                'joint_states_age_s': None if age is None else round(age, 2),
                'camera_topic': self.settings.camera_topic,
                'camera': self._image is not None,
                'camera_error': self._image_error,
            }

    # -- recipe analysis ----------------------------------------------------------------------
    def _service_ready(self, name: str) -> bool:
        return not self.cmd.wait_for_graph(timeout_s=0.0, services=[name], actions=False)

    def analyze(self, text: str) -> dict:
        """Parse the text (/recipe/parse) and resolve every verb (/akg/resolve_action)."""
        with self._calls:
            if not self._service_ready('/recipe/parse'):
                return {'ok': False, 'error': '/recipe/parse is not available (is recipe_parser running?)'}
            parsed_msg = self.cmd.parse(text, timeout_s=self.settings.parse_timeout_s)
            if parsed_msg is None:
                return {'ok': False,
                        'error': f'no answer from /recipe/parse within {self.settings.parse_timeout_s:g} s'}
            parsed = convert.to_plain(parsed_msg)
            out = {'ok': bool(parsed.get('ok')), 'error': parsed.get('error', ''), 'recipe': parsed,
                   'sentences': convert.highlight_spans(parsed), 'verbs': [], 'plan': None}
            if not out['ok']:
                if not out['error']:
                    out['error'] = 'the parser refused the recipe (no reason given)'
                return out
            resolver_up = self._service_ready('/akg/resolve_action')
            for row in convert.verb_rows(parsed):
                if not resolver_up:
                    row['resolution'] = {'ok': False, 'error': '/akg/resolve_action is not available '
                                         '(is akg_reasoner running?)', 'match_kind': 'none'}
                else:
                    resp = self.cmd.resolve(row['lemma'], row['object'], row['sentence'],
                                            timeout_s=self.settings.resolve_timeout_s)
                    if resp is None:
                        row['resolution'] = {'ok': False, 'match_kind': 'none', 'error':
                                             f'no answer from /akg/resolve_action within '
                                             f'{self.settings.resolve_timeout_s:g} s'}
                    else:
                        row['resolution'] = convert.to_plain(resp)
                        if not resp.ok and row['sentence']:
                            self._retry_without_context(row)
                out['verbs'].append(row)
            out['plan'] = self._plan_of(text)
            return out

    def _retry_without_context(self, row: dict) -> None:
        """The context is optional: when the reasoner refuses the call, ask again with verb and object only."""
        refused = row['resolution'].get('error', '')
        resp = self.cmd.resolve(row['lemma'], row['object'], '', timeout_s=self.settings.resolve_timeout_s)
        if resp is not None and resp.ok:
            row['resolution'] = convert.to_plain(resp)
            row['resolution']['context_refused'] = refused

    def _plan_of(self, text: str) -> dict:
        """The executive's plan per sentence (/bakebot/plan_recipe), or why there is none."""
        name = self.settings.plan_service
        if self._plan is None:
            return {'ok': False, 'error': 'no plan service configured (parameter plan_service)', 'sentences': []}
        if not self._plan.service_is_ready():
            return {'ok': False, 'error': f'{name} is not available: the plan appears as the executive runs it',
                    'sentences': []}
        future = self._plan.call_async(PlanRecipe.Request(recipe_text=text))
        deadline = time.monotonic() + self.settings.plan_timeout_s
        while not future.done() and time.monotonic() < deadline:
            time.sleep(0.01)
        if not future.done():
            future.cancel()
            return {'ok': False, 'error': f'no answer from {name} within {self.settings.plan_timeout_s:g} s',
                    'sentences': []}
        resp = convert.to_plain(future.result())
        resp.pop('plan_json', None)
        if not resp.get('ok') and not resp.get('error'):
            resp['error'] = 'the executive could not plan the recipe (no reason given)'
        return resp

    def resolve(self, verb: str, obj: str, context: str) -> dict:
        """One verb through /akg/resolve_action."""
        with self._calls:
            if not self._service_ready('/akg/resolve_action'):
                return {'ok': False, 'error': '/akg/resolve_action is not available (is akg_reasoner running?)'}
            resp = self.cmd.resolve(verb, obj, context, timeout_s=self.settings.resolve_timeout_s)
        if resp is None:
            return {'ok': False, 'error': 'no answer from /akg/resolve_action'}
        return convert.to_plain(resp)

    # -- runs ---------------------------------------------------------------------------------
    def start_run(self, text: str) -> dict:
        """Send the ExecuteRecipe goal; one run at a time."""
        with self._lock:
            if self._run is not None and self._run.accepted and not self.cmd.is_task_complete():
                return {'ok': False, 'error': 'a recipe is already running; cancel it first'}
            meta = RunMeta(run_id=uuid.uuid4().hex[:12], recipe_id='web-' + uuid.uuid4().hex[:8], text=text,
                           started_wall_s=time.time() - 0.5, answers=self._answers)
            self._run = meta
        accepted = self.cmd.execute(text, recipe_id=meta.recipe_id, timeout_s=self.settings.goal_timeout_s)
        with self._lock:
            meta.accepted = accepted
            meta.error = '' if accepted else (self.cmd.error or 'goal not accepted')
        self.node.get_logger().info(f'run {meta.recipe_id}: ' + ('accepted' if accepted else meta.error))
        return {'ok': accepted, 'run_id': meta.run_id, 'recipe_id': meta.recipe_id, 'error': meta.error}

    def cancel(self) -> dict:
        """Cancel the running goal."""
        with self._lock:
            meta = self._run
        if meta is None or not meta.accepted or self.cmd.is_task_complete():
            return {'ok': False, 'error': 'nothing is running'}
        meta.cancel_requested = True
        ok = self.cmd.cancel()
        return {'ok': bool(ok), 'error': '' if ok else 'no answer to the cancel request'}

    def answer_help(self, answer: str, request_id: str, note: str) -> dict:
        """Answer a help request through /bakebot/help_response."""
        if not self._service_ready('/bakebot/help_response'):
            return {'accepted': False, 'message': '/bakebot/help_response is not available'}
        resp = self.cmd.answer_help(answer, request_id, note, timeout_s=self.settings.help_timeout_s)
        if resp is None:
            res = {'accepted': False, 'message': 'no answer from /bakebot/help_response'}
        else:
            res = {'accepted': bool(resp.accepted), 'message': resp.message}
        if request_id:
            with self._lock:
                self._answers[request_id] = dict(res, answer=answer)
        return res

    def _plain(self, msg) -> dict:
        """`convert.to_plain(msg)`, cached per message object (the SSE loop converts the same messages often)."""
        hit = self._conv.get(id(msg))
        if hit is not None and hit[0] is msg:
            return hit[1]
        plain = convert.to_plain(msg)
        if len(self._conv) > 5000:
            self._conv.clear()
        self._conv[id(msg)] = (msg, plain)
        return plain

    def run_snapshot(self) -> dict:
        """The current run as the page shows it."""
        with self._lock:
            meta = self._run
        statuses_all = [self._plain(s) for s in list(self.cmd.statuses)[-300:]]
        helps_all = [self._plain(h) for h in list(self.cmd.help_requests)[-200:]]
        own_done = meta is None or self.cmd.is_task_complete() or not meta.accepted
        watch = run_state.observed_recipe(statuses_all, meta, not own_done)
        if watch:
            # a recipe started elsewhere (/recipe/text, another client): what /bakebot/status and the help
            # requests say about it (its feedback and result go to whoever sent the goal)
            statuses = [s for s in statuses_all if s.get('recipe_id') == watch]
            seen = RunMeta(run_id='observed-' + watch, recipe_id=watch, text='', started_wall_s=0.0,
                           accepted=True, answers=self._answers)
            done = bool(statuses) and statuses[-1].get('state') in run_state.END_STATES
            snap = run_state.snapshot(seen, [], statuses, [h for h in helps_all if h.get('recipe_id') == watch],
                                      None, done)
            snap['observed'] = True
            snap['final'] = statuses[-1] if done else None
        elif meta is None:
            snap = run_state.snapshot(None, [], [], [], None, True)
        else:
            feedback = [self._plain(f) for f in self.cmd.all_feedback()] if meta.accepted else []
            statuses = [s for s in statuses_all if s.get('recipe_id') == meta.recipe_id]
            helps = [h for h in helps_all if h.get('recipe_id') == meta.recipe_id]
            result = self.cmd.get_result() if meta.accepted else None
            snap = run_state.snapshot(meta, feedback, statuses, helps,
                                      None if result is None else self._plain(result), own_done)
        mine = snap.get('recipe_id')
        snap['graph_errors'] = [{'recipe_id': s.get('recipe_id', ''), 'state': s.get('state'),
                                 'message': s.get('message', '')}
                                for s in statuses_all[-50:]
                                if s.get('state') in run_state.ERROR_STATES and s.get('recipe_id') != mine][-5:]
        return snap

    # -- the robot ----------------------------------------------------------------------------
    def robot_frame(self) -> dict | None:
        """Link positions (FK of /robot_description at /joint_states), recomputed at most every robot_period_s."""
        now = time.monotonic()
        with self._lock:
            model, joints, jwall = self._model, dict(self._joints), self._joints_wall
            if self._frame is not None and now - self._frame_wall < self.settings.robot_period_s:
                return self._frame
        world = self.world_state()
        if model is None and world is None:
            return None
        frame = model.frame(joints) if model is not None else {'robot': '', 'root': '', 'segments': [], 'links': {}}
        frame['joints'] = joints          # the 3D view sets these on the URDF it loaded
        frame['joint_states'] = bool(jwall)
        frame['stale'] = not jwall or now - jwall > self.settings.joint_states_stale_s
        frame['joint_count'] = len(joints)
        frame['world'] = world
        with self._lock:
            self._frame, self._frame_wall = frame, now
        return frame

    def robot_urdf(self) -> str | None:
        """/robot_description with its meshes as /api/mesh/<i> URLs (None before it arrived)."""
        with self._lock:
            return self._meshes.urdf if self._meshes is not None else None

    def robot_mesh(self, name: str) -> tuple[str, bytes] | None:
        """A mesh named by /robot_description, by its index name (``3.stl``)."""
        with self._lock:
            meshes = self._meshes
        return meshes.mesh(name) if meshes is not None else None

    def camera_png(self) -> bytes | None:
        """The latest camera image as PNG (re-encoded at most every camera_period_s)."""
        now = time.monotonic()
        with self._lock:
            img = self._image
            if self._png is not None and now - self._png_wall < self.settings.camera_period_s:
                return self._png
        if img is None:
            return None
        try:
            png = image_to_png(img)
            err = ''
        except ValueError as exc:
            png, err = None, str(exc)
        with self._lock:
            self._png, self._png_wall, self._image_error = png, now, err
        return png
