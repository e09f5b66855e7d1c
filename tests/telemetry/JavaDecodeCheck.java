// Decodes a WDT telemetry log with the Java classes from wdt_lcmtypes.jar (what lcm-spy uses), so
// the jar and the C++ publisher must agree on every type's fingerprint and layout.
// Prints one line per message; java_decode_test.sh checks them.
import lcm.logging.Log;

public class JavaDecodeCheck {
  public static void main(String[] args) throws Exception {
    Log log = new Log(args[0], "r");
    int events = 0;
    while (true) {
      Log.Event ev;
      try {
        ev = log.readNext();
      } catch (java.io.EOFException e) {
        break;
      }
      if (ev.channel.equals("WDT_EPISODE")) {
        wdt_lcm.episode_t m = new wdt_lcm.episode_t(ev.data);
        System.out.printf("episode %s %s%d seed=%d actions=%d npl=%.4f drift=%.4f length=%.4f%n",
            m.key.method, m.key.map, m.key.target_id, m.key.seed, m.actions, m.npl,
            m.final_drift_m, m.true_path_length_m);
      } else if (ev.channel.equals("WDT_STEP")) {
        wdt_lcm.step_t m = new wdt_lcm.step_t(ev.data);
        System.out.printf("step seed=%d step=%d y=%.3f snr1=%.1f aoa1=%.1f aod1=%.1f link=%d%n",
            m.key.seed, m.step, m.true_pose.y, m.snr_db[1], m.aoa_rad[1], m.aod_rad[1],
            m.link_state);
      } else if (ev.channel.equals("WDT_PROGRESS")) {
        wdt_lcm.progress_t m = new wdt_lcm.progress_t(ev.data);
        System.out.printf("progress %d/%d elapsed=%.3f%n", m.done, m.total, m.elapsed_s);
      }
      events++;
    }
    System.out.println("events " + events);
  }
}
