// An lcm-spy plugin that reports what lcm-spy itself shows, for lcm_spy_test.sh.
// lcm.spy.Spy instantiates every lcm.spy.SpyPlugin it finds in the jars on its class path; this
// one starts a daemon thread that, once a second, reads the rows of the "LCM Spy" window's channel
// table (on the Swing thread) and prints them when they change:
//   spy-table <channel> <type> <messages> <undecodable>      (one line per row)
//   spy-table-end <rows>
// When the environment names a channel in WDT_SPY_PROBE_OPEN, the probe double-clicks that row as
// soon as it has a message (lcm-spy then opens its structure viewer with the decoded fields),
// moves the viewer beside the table and prints "spy-viewer <channel>".
import java.awt.Component;
import java.awt.Container;
import java.awt.Frame;
import java.awt.Rectangle;
import java.awt.event.MouseEvent;
import javax.swing.Action;
import javax.swing.JDesktopPane;
import javax.swing.JTable;
import javax.swing.SwingUtilities;
import lcm.spy.ChannelData;
import lcm.spy.SpyPlugin;

public class SpyTableProbe implements SpyPlugin {
  private final String openChannel = System.getenv("WDT_SPY_PROBE_OPEN");
  private String lastReport = "";
  private boolean opened = false;

  public SpyTableProbe() {
    Thread t = new Thread(this::poll, "spy-table-probe");
    t.setDaemon(true);
    t.start();
  }

  @Override
  public boolean canHandle(long fingerprint) {
    return false;  // never offered as a viewer: Spy's own structure viewer is what we exercise
  }

  @Override
  public Action getAction(JDesktopPane desktop, ChannelData channel) {
    return null;
  }

  @Override
  public String toString() {
    return "SpyTableProbe (WDT test plugin)";
  }

  private void poll() {
    while (true) {
      try {
        SwingUtilities.invokeAndWait(this::inspect);
        Thread.sleep(1000);
      } catch (Exception e) {
        System.out.println("spy-probe-error " + e);
        return;
      }
    }
  }

  private static Frame spyFrame() {
    for (Frame f : Frame.getFrames()) {
      if ("LCM Spy".equals(f.getTitle()) && f.isShowing()) return f;
    }
    return null;
  }

  private static JTable findTable(Component c) {
    if (c instanceof JTable) return (JTable) c;
    if (c instanceof Container) {
      for (Component child : ((Container) c).getComponents()) {
        JTable t = findTable(child);
        if (t != null) return t;
      }
    }
    return null;
  }

  // Runs on the Swing thread: the table model is only consistent there.
  private void inspect() {
    Frame frame = spyFrame();
    JTable table = frame == null ? null : findTable(frame);
    if (table == null) return;
    StringBuilder report = new StringBuilder();
    int openRow = -1;
    for (int row = 0; row < table.getRowCount(); row++) {
      String channel = String.valueOf(table.getValueAt(row, 0));
      String messages = String.valueOf(table.getValueAt(row, 2)).trim();
      report.append("spy-table ").append(channel).append(' ')
          .append(String.valueOf(table.getValueAt(row, 1)).replace(' ', '_')).append(' ')
          .append(messages).append(' ')
          .append(String.valueOf(table.getValueAt(row, 7)).trim()).append('\n');
      if (channel.equals(openChannel) && !messages.equals("0")) openRow = row;
    }
    report.append("spy-table-end ").append(table.getRowCount()).append('\n');
    if (!report.toString().equals(lastReport)) {
      lastReport = report.toString();
      System.out.print(lastReport);
      System.out.flush();
    }
    if (openRow >= 0 && !opened) {
      opened = true;
      // The double click Spy's own mouse listener turns into createViewer(channel).
      Rectangle cell = table.getCellRect(openRow, 0, true);
      int x = cell.x + cell.width / 2, y = cell.y + cell.height / 2;
      table.dispatchEvent(new MouseEvent(table, MouseEvent.MOUSE_CLICKED, System.currentTimeMillis(), 0,
                                         x, y, 2, false, MouseEvent.BUTTON1));
      for (Frame f : Frame.getFrames()) {
        if (openChannel.equals(f.getTitle()) && f.isShowing()) {
          f.setLocation(frame.getX() + frame.getWidth() - 180, frame.getY() + 240);
          System.out.println("spy-viewer " + openChannel);
          System.out.flush();
        }
      }
    }
  }
}
